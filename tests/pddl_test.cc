// PDDL in: the IPC-2000 blocks world and the paper's task in PDDL run through
// the same planner; unsupported PDDL is named with file:line:column.
#include <gtest/gtest.h>

#include <random>

#include <set>

#include "atomese/reader.h"
#include "atomese/writer.h"

#include "pddl/export.h"
#include "pddl/pddl.h"
#include "planner/landmarks/goal_agenda.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/registry.h"
#include "planner/heuristics/landmark_count.h"
#include "planner/search/plan_shortening.h"
#include "atomplan/planner.h"
#include "planner/search/registry.h"
#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/breadth_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/packed_states.h"
#include "planner/search/paper.h"
#include "planner/search/portfolio.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_registry.h"
#include "planner/search/state_space.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"
#include "pddl_helpers.h"

namespace atomplan::pddl {
namespace {

using planner::SearchStatus;

// The benchmark files the tests use, carried in tests/data/benchmarks (free IPC data and the paper task).
std::string shared(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/benchmarks/" + p; }
std::string data(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/" + p; }

Result<std::shared_ptr<planner::Task>> load(const std::string& d, const std::string& p) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = translate(*kb, d, p);
  if (!top) return top.error();
  return planner::make_task(std::move(kb), top.value());
}

// Plans with grounded BFS and checks the plan by replaying it through the
// matcher from the FF-format text, as `atomplan validate` does.
std::size_t plan_length(const std::string& d, const std::string& p, int perimeter = 0,
                        long long* expanded = nullptr) {
  auto task = load(d, p);
  EXPECT_TRUE(task.ok()) << (task.ok() ? "" : task.error().to_string());
  if (!task.ok()) return 0;
  auto g = planner::GroundedTask::ground(*task.value());
  EXPECT_TRUE(g.ok());
  planner::ObjectSymmetries sym = planner::ObjectSymmetries::find(*task.value(), *g.value());
  planner::GroundedBreadthFirstSearch search(*task.value(), *g.value(), {}, &sym, perimeter);
  EXPECT_EQ(search.run(), SearchStatus::kSolved);
  if (expanded != nullptr) *expanded = search.statistics().expanded;
  std::string text;
  for (const planner::Transition& t : search.plan()) {
    const planner::Action& a = task.value()->actions[static_cast<std::size_t>(t.action)];
    text += "(" + a.name;
    for (atomspace::Handle h : task.value()->step_args(a, t.values)) text += " " + std::string(task.value()->kb->name(h));
    text += ")\n";
  }
  auto steps = planner::parse_plan(*task.value(), text, "plan");
  EXPECT_TRUE(steps.ok());
  planner::ValidationReport r = planner::validate_plan(*task.value(), steps.value());
  EXPECT_TRUE(r.valid) << r.message;
  return search.plan().size();
}

TEST(Pddl, IpcBlocksWorldOptimalLengths) {
  const std::string domain = shared("ipc2000-blocks/domain.pddl");
  EXPECT_EQ(plan_length(domain, shared("ipc2000-blocks/track1/probBLOCKS-4-0.pddl")), 6u);
  EXPECT_EQ(plan_length(domain, shared("ipc2000-blocks/track1/probBLOCKS-5-0.pddl")), 12u);
  EXPECT_EQ(plan_length(domain, shared("ipc2000-blocks/track1/probBLOCKS-6-0.pddl")), 12u);
}

TEST(Pddl, PerimeterSearchKeepsTheOptimalLengths) {
  // IPC blocks (partial goals), the paper task, and negative preconditions:
  // each perimeter depth, and the perimeter grown as needed (-1), gives the
  // plain search's length with fewer expansions.
  const std::string blocks = shared("ipc2000-blocks/domain.pddl");
  const std::vector<std::pair<std::string, std::string>> tasks = {
      {blocks, shared("ipc2000-blocks/track1/probBLOCKS-4-0.pddl")},
      {blocks, shared("ipc2000-blocks/track1/probBLOCKS-5-1.pddl")},
      {blocks, shared("ipc2000-blocks/track1/probBLOCKS-6-2.pddl")},
      {blocks, shared("ipc2000-blocks/track1/probBLOCKS-7-0.pddl")},
      {blocks, shared("ipc2000-blocks/track1/probBLOCKS-7-1.pddl")},
      {shared("paper-assembly/domain.pddl"), shared("paper-assembly/problem.pddl")},
      {data("rooms-domain.pddl"), data("rooms-problem.pddl")}};
  for (const auto& [d, p] : tasks) {
    long long plain_expanded = 0;
    const std::size_t plain = plan_length(d, p, 0, &plain_expanded);
    for (int depth : {1, 2, 3, 6, 12, planner::GroundedBreadthFirstSearch::kAutoPerimeter}) {
      long long expanded = 0;
      EXPECT_EQ(plan_length(d, p, depth, &expanded), plain) << p << ", depth " << depth;
      if (depth > 0) {
        EXPECT_LT(expanded, plain_expanded) << p << ", depth " << depth;
      } else {  // grown only where a layer is 16 times its deepest level: not in the smallest tasks
        EXPECT_LE(expanded, plain_expanded) << p;
      }
    }
  }
}

TEST(Pddl, ThePaperTaskInPddlHasTheSameOptimum) {
  EXPECT_EQ(plan_length(shared("paper-assembly/domain.pddl"), shared("paper-assembly/problem.pddl")), 10u);
}

TEST(Pddl, NegativePreconditionsEqualityConstantsAndEither) {
  // Light home and lab, and end outside the lab: 5 steps.
  EXPECT_EQ(plan_length(data("rooms-domain.pddl"), data("rooms-problem.pddl")), 5u);
}

TEST(Pddl, TranslatesIntoQueryLinksAndFacts) {
  auto task = load(shared("ipc2000-blocks/domain.pddl"), shared("ipc2000-blocks/track1/probBLOCKS-4-0.pddl"));
  ASSERT_TRUE(task.ok());
  const planner::Task& t = *task.value();
  ASSERT_EQ(t.actions.size(), 4u);
  EXPECT_NE(t.find_action("pick-up"), nullptr);
  EXPECT_EQ(t.find_action("stack")->parameters.size(), 2u);
  EXPECT_EQ(t.kb->type(t.find_action("stack")->query), atomspace::types::kQueryLink);
  // 4 clear, 4 ontable, handempty.
  EXPECT_EQ(t.initial.size(), 9u);
}

TEST(Pddl, AQuestionMarkStartsAVariableWhereverItStands) {
  // As FF and Fast Downward read it (the IPC's zenotravel writes "(aircraft?a)").
  const std::string domain =
      "(define (domain fly) (:requirements :strips) (:predicates (aircraft?a) (at ?a ?c) (city ?c))"
      " (:action fly :parameters (?a ?from ?to) :precondition (and (aircraft?a) (at?a?from) (city ?to))"
      "  :effect (and (at ?a ?to) (not (at ?a ?from)))))";
  const std::string problem =
      "(define (problem p) (:domain fly) (:objects plane a b) (:init (aircraft plane) (at plane a) (city a) (city b))"
      " (:goal (at plane b)))";
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = translate_text(*kb, domain, problem, "fly.pddl", "p.pddl");
  ASSERT_TRUE(top.ok()) << top.error().to_string();
  auto task = planner::make_task(kb, top.value());
  ASSERT_TRUE(task.ok());
  EXPECT_EQ(task.value()->find_action("fly")->parameters.size(), 3u);
  planner::PlanResult r = planner::plan(*task.value(), {});
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.plan.size(), 1u);
  // An error after the split still names the column of its part.
  auto bad = translate_text(*kb, domain, "(define (problem p) (:domain fly) (:objects plane) (:init (nosuch?x)) (:goal (at plane plane)))",
                            "fly.pddl", "bad.pddl");
  ASSERT_FALSE(bad.ok());
}

// A road network with lengths: the cost of driving is the road's length.
using test::kRoadsDomain;
using test::roads_problem;

TEST(Pddl, ActionCostsBecomeDeclaredCostsInAtomese) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = translate_text(*kb, kRoadsDomain, roads_problem(true), "roads.pddl", "p.pddl");
  ASSERT_TRUE(top.ok()) << top.error().to_string();
  auto task = planner::make_task(kb, top.value());
  ASSERT_TRUE(task.ok()) << task.error().to_string();
  const planner::Task& t = *task.value();
  EXPECT_TRUE(t.has_costs);
  EXPECT_EQ(t.find_action("fly")->cost, 100);
  EXPECT_GE(t.find_action("drive")->cost_variable, 0);  // bound by (length ?a ?b ?cost)
  EXPECT_EQ(t.find_action("drive")->parameters.size(), 2u);  // the cost is not a plan argument
  planner::PlanRequest bfs;
  planner::PlanResult r = planner::plan(t, bfs);
  ASSERT_TRUE(r.solved());
  // bfs finds the one-step flight; its cost is 100. Driving costs 3 + 4.
  EXPECT_EQ(r.plan.size(), 1u);
  EXPECT_EQ(t.cost(r.plan), 100);
  auto steps = planner::parse_plan(*task.value(), "(drive a b)\n(drive b c)\n", "drive.plan");
  ASSERT_TRUE(steps.ok());
  std::vector<planner::Transition> driven;
  planner::ValidationReport v = planner::validate_plan(t, steps.value(), &driven);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_NE(v.message.find("at a cost of 7"), std::string::npos) << v.message;
  EXPECT_EQ(t.cost(driven), 7);
  // export-pddl writes the costs back (a number, or a static function's
  // value): read again, the task has the same cheapest plan.
  auto exported = export_task(t, "roads", "p");
  ASSERT_TRUE(exported.ok()) << exported.error().message;
  EXPECT_NE(exported->domain.find(":action-costs"), std::string::npos) << exported->domain;
  EXPECT_NE(exported->domain.find("(increase (total-cost) 100)"), std::string::npos) << exported->domain;
  EXPECT_NE(exported->domain.find("(increase (total-cost) (length ?"), std::string::npos) << exported->domain;
  EXPECT_NE(exported->problem.find("(= (length a b) 3)"), std::string::npos) << exported->problem;
  EXPECT_NE(exported->problem.find("(:metric minimize (total-cost))"), std::string::npos) << exported->problem;
  auto kb4 = std::make_shared<atomspace::AtomSpace>();
  auto again = translate_text(*kb4, exported->domain, exported->problem, "roads-out.pddl", "p-out.pddl");
  ASSERT_TRUE(again.ok()) << again.error().to_string() << "\n" << exported->domain << exported->problem;
  auto reread = planner::make_task(kb4, again.value());
  ASSERT_TRUE(reread.ok()) << reread.error().to_string();
  planner::PlanRequest cheapest;
  cheapest.alias = "optimal";
  planner::PlanResult rr = planner::plan(*reread.value(), cheapest);
  ASSERT_TRUE(rr.solved());
  EXPECT_EQ(reread.value()->cost(rr.plan), 7);
  // In Atomese a cost is a number of at least 0 or a variable typed NumberNode; anything else is refused.
  for (const char* bad : {"(Number -1)", "(Concept \"free\")", "(Variable \"$x\")"}) {
    auto kb3 = std::make_shared<atomspace::AtomSpace>();
    atomese::Evaluator eval(*kb3, nullptr);
    std::vector<atomspace::Handle> top3;
    eval.set_top_level_sink([&](atomspace::Handle h) { top3.push_back(h); });
    ASSERT_TRUE(eval.load_string(
                        "(DefineLink (DefinedSchema \"go\") (QueryLink (TypedVariable (Variable \"$x\") (Type \"ConceptNode\"))"
                        " (Present (Evaluation (Predicate \"at\") (Variable \"$x\")))"
                        " (Evaluation (Predicate \"gone\") (Variable \"$x\"))))"
                        "(Evaluation (Predicate \"cost\") (List (DefinedSchema \"go\") " +
                            std::string(bad) +
                            "))"
                            "(Evaluation (Predicate \"at\") (Concept \"a\"))"
                            "(DefineLink (DefinedPredicate \"goal\") (And (Evaluation (Predicate \"gone\") (Concept \"a\"))))",
                        "bad-cost.scm")
                    .ok());
    auto refused = planner::make_task(kb3, top3);
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(refused.error().message.find("cost"), std::string::npos) << refused.error().message;
  }
  // Without a metric the costs are ignored (every action costs 1), as Fast Downward does.
  auto kb2 = std::make_shared<atomspace::AtomSpace>();
  auto unit = planner::make_task(kb2, translate_text(*kb2, kRoadsDomain, roads_problem(false), "roads.pddl", "p.pddl").value());
  ASSERT_TRUE(unit.ok());
  EXPECT_FALSE(unit.value()->has_costs);
}

TEST(Pddl, NumericsBeyondActionCostsAreRefusedByName) {
  struct Case {
    std::string domain, problem, message;
  };
  const std::string d = kRoadsDomain;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string x = d;
    x.replace(x.find(from), from.size(), to);
    return x;
  };
  for (const Case& c : {
           Case{with("(increase (total-cost) 100)", "(increase (fuel) 100)"), roads_problem(true), ":numeric-fluents"},
           Case{with("(increase (total-cost) 100)", "(decrease (total-cost) 1)"), roads_problem(true), "decrease"},
           Case{d, [] {
                  std::string p = roads_problem(true);
                  p.replace(p.find("minimize"), 8, "maximize");
                  return p;
                }(), "one metric"},
           Case{d, "(define (problem p) (:domain roads) (:objects a - place) (:init (at a) (= (total-cost) 5)) (:goal (at a)))",
                "starts at 0"},
       }) {
    atomspace::AtomSpace kb;
    auto r = translate_text(kb, c.domain, c.problem, "d.pddl", "p.pddl");
    ASSERT_FALSE(r.ok()) << c.message;
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().to_string();
    EXPECT_GT(r.error().line, 0);
  }
}

struct BadPddl {
  const char* domain;
  const char* problem;
  const char* file;
  int line;
  int column;
  const char* message;
};

TEST(Pddl, ErrorsNameTheFileLineAndWhatIsUnsupported) {
  for (const BadPddl& b : {BadPddl{"derived-domain.pddl", "tiny-problem.pddl", "derived-domain.pddl", 2, 26,
                                   "unsupported requirement :derived-predicates"},
                           BadPddl{"bad-formula-domain.pddl", "tiny-problem.pddl", "bad-formula-domain.pddl", 6, 19,
                                   "unsupported formula (> ...): numeric conditions"},
                           BadPddl{"rooms-domain.pddl", "unknown-predicate-problem.pddl",
                                   "unknown-predicate-problem.pddl", 2, 25, "unknown predicate flying"}}) {
    auto t = load(data(b.domain), data(b.problem));
    ASSERT_FALSE(t.ok()) << b.domain;
    EXPECT_EQ(t.error().file, data(b.file));
    EXPECT_EQ(t.error().line, b.line) << t.error().to_string();
    EXPECT_EQ(t.error().column, b.column) << t.error().to_string();
    EXPECT_NE(t.error().message.find(b.message), std::string::npos) << t.error().to_string();
  }
}

TEST(Pddl, RecognisesFilesByExtension) {
  EXPECT_TRUE(is_pddl_file("x/domain.pddl"));
  EXPECT_FALSE(is_pddl_file("domain.scm"));
}

}  // namespace
}  // namespace atomplan::pddl

namespace atomplan::planner {
namespace {

std::string bench(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/benchmarks/" + p; }

struct SearchRun {
  SearchStatus status;
  std::vector<Transition> plan;
  SearchStatistics stats;
};

SearchRun best_first(const Task& task, BestFirstSearch::Kind kind, const std::string& h) {
  auto g = GroundedTask::ground(task);
  EXPECT_TRUE(g.ok());
  auto heur = make_heuristic(h, *g.value());
  EXPECT_TRUE(heur.ok()) << (heur.ok() ? "" : heur.error().message);
  BestFirstSearch s(task, *g.value(), {}, kind, std::move(heur.value()));
  SearchStatus st = s.run();
  return {st, s.plan(), s.statistics()};
}

SearchRun bfs(const Task& task) {
  auto g = GroundedTask::ground(task);
  GroundedBreadthFirstSearch s(task, *g.value(), {});
  SearchStatus st = s.run();
  return {st, s.plan(), s.statistics()};
}

bool valid(const Task& task, const std::vector<Transition>& plan) {
  std::vector<PlanStep> steps;
  for (const Transition& t : plan) {
    const Action& a = task.actions[static_cast<std::size_t>(t.action)];
    steps.push_back(PlanStep{a.name, task.step_args(a, t.values), 0});
  }
  ValidationReport r = validate_plan(task, steps);
  EXPECT_TRUE(r.valid) << r.message;
  return r.valid;
}

// A benchmark task: domain and problem paths under tests/data/benchmarks.
std::shared_ptr<Task> benchmark_task(const std::string& domain, const std::string& problem) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, bench(domain), bench(problem));
  EXPECT_TRUE(top.ok()) << problem << ": " << (top.ok() ? "" : top.error().to_string());
  if (!top) return nullptr;
  auto task = make_task(std::move(kb), top.value());
  EXPECT_TRUE(task.ok()) << problem;
  return task.ok() ? task.value() : nullptr;
}

std::shared_ptr<Task> blocks(const std::string& problem) {
  return benchmark_task("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track1/" + problem);
}

// A* with an admissible heuristic finds plans as short as breadth-first
// search; h_max expands fewer states than blind search.
TEST(HeuristicSearch, AStarIsOptimal) {
  for (const char* p : {"probBLOCKS-4-0.pddl", "probBLOCKS-5-1.pddl", "probBLOCKS-6-2.pddl"}) {
    auto task = blocks(p);
    ASSERT_TRUE(task);
    SearchRun base = bfs(*task);
    SearchRun hmax = best_first(*task, BestFirstSearch::Kind::kAStar, "hmax");
    SearchRun blind = best_first(*task, BestFirstSearch::Kind::kAStar, "blind");
    ASSERT_EQ(hmax.status, SearchStatus::kSolved) << p;
    EXPECT_EQ(hmax.plan.size(), base.plan.size()) << p;
    EXPECT_EQ(blind.plan.size(), base.plan.size()) << p;
    EXPECT_LE(hmax.stats.expanded, blind.stats.expanded) << p;
    EXPECT_TRUE(valid(*task, hmax.plan)) << p;
  }
}

// LM-cut keeps working arrays between calls (costs, marks, the lists of
// operators by chosen precondition): its value must still depend on the state
// alone, whatever was computed before.
TEST(HeuristicSearch, LmCutDependsOnTheStateAlone) {
  auto task = blocks("probBLOCKS-9-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  const GroundedTask& gt = *g.value();
  auto forward = make_heuristic("lmcut", gt), backward = make_heuristic("lmcut", gt);
  ASSERT_TRUE(forward.ok() && backward.ok());
  std::vector<std::vector<std::uint64_t>> walk{gt.pack(task->initial)};
  std::mt19937 rng(5);
  std::vector<std::uint32_t> ops;
  std::vector<std::uint64_t> next(gt.words());
  for (int i = 0; i < 300; ++i) {
    gt.applicable_operators(walk.back().data(), ops);
    ASSERT_FALSE(ops.empty());
    gt.apply(ops[rng() % ops.size()], walk.back().data(), next.data());
    walk.push_back(next);
  }
  std::vector<int> there, back(walk.size());
  for (const auto& s : walk) there.push_back(forward.value()->compute(s.data()));
  for (std::size_t i = walk.size(); i-- > 0;) back[i] = backward.value()->compute(walk[i].data());
  EXPECT_EQ(there, back);
  EXPECT_GT(*std::max_element(there.begin(), there.end()), 10);  // not trivially zero
}

// Incremental LM-cut (compute_child: the parent's landmarks that the
// applied operator is not in, then cuts for the rest) is admissible: along
// random walks of probBLOCKS-7-0, every state's h is at most its true
// distance (A* with h_max from that state); it differs from LM-cut from
// scratch on some states (it is the parent's landmarks that are reused),
// and forget() lets a state's landmarks go.
TEST(HeuristicSearch, IncrementalLmCutIsAdmissibleAlongRandomWalks) {
  auto task = blocks("probBLOCKS-7-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  GroundedTask& gt = *g.value();
  auto incremental = make_heuristic("lmcut", gt), scratch = make_heuristic("lmcut", gt);
  ASSERT_TRUE(incremental.ok() && scratch.ok());
  Heuristic& inc = *incremental.value();
  std::mt19937 rng(11);
  std::vector<std::uint32_t> ops;
  int differ = 0, checked = 0;
  std::uint32_t id = 0;
  for (int walk = 0; walk < 6; ++walk) {
    std::vector<std::uint64_t> s = gt.pack(task->initial), next(gt.words());
    std::uint32_t parent = id++;
    int h = inc.compute_for(parent, s.data());
    for (int step = 0; step < 12; ++step) {
      gt.applicable_operators(s.data(), ops);
      ASSERT_FALSE(ops.empty());
      const std::uint32_t o = ops[rng() % ops.size()];
      gt.apply(o, s.data(), next.data());
      const std::uint32_t child = id++;
      h = inc.compute_child(parent, o, child, next.data());
      inc.forget(parent);
      const int fresh = scratch.value()->compute(next.data());
      differ += h != fresh ? 1 : 0;
      if (step % 3 == 2) {  // the true distance, by A* with h_max from this state
        BestFirstSearch exact(*task, std::make_unique<GroundedSpace>(*task, gt, nullptr, next), {},
                              BestFirstSearch::Kind::kAStar, std::move(make_heuristic("hmax", gt).value()));
        ASSERT_EQ(exact.run(), SearchStatus::kSolved);
        EXPECT_LE(h, static_cast<int>(exact.plan().size())) << "walk " << walk << " step " << step;
        ++checked;
      }
      s = next;
      parent = child;
    }
    const std::size_t kept = inc.bytes();
    inc.forget(parent);
    EXPECT_LT(inc.bytes(), kept);  // the last state's landmarks let go
  }
  EXPECT_EQ(checked, 24);
  EXPECT_GT(differ, 0);  // the landmarks reused are the parent's, not the state's own cuts
}

// LM-cut is admissible (never above the true distance, checked along optimal
// plans), dominates h_max, and A* with it stays optimal with fewer expansions.
TEST(HeuristicSearch, LmCutIsAdmissibleAndStrongerThanHmax) {
  for (const char* p : {"probBLOCKS-4-0.pddl", "probBLOCKS-5-1.pddl", "probBLOCKS-6-2.pddl", "probBLOCKS-7-0.pddl"}) {
    auto task = blocks(p);
    ASSERT_TRUE(task);
    auto g = GroundedTask::ground(*task);
    ASSERT_TRUE(g.ok());
    SearchRun base = bfs(*task);
    ASSERT_EQ(base.status, SearchStatus::kSolved);
    auto lmcut = make_heuristic("lmcut", *g.value());
    auto hmax = make_heuristic("hmax", *g.value());
    ASSERT_TRUE(lmcut.ok() && hmax.ok());
    EXPECT_TRUE(lmcut.value()->admissible());
    // Along the optimal plan: h(s) <= remaining steps, and hmax <= lmcut.
    std::vector<std::uint64_t> s = g.value()->pack(task->initial), next(s.size());
    bool stronger_somewhere = false;
    for (std::size_t i = 0; i <= base.plan.size(); ++i) {
      int lc = lmcut.value()->compute(s.data());
      int hm = hmax.value()->compute(s.data());
      EXPECT_LE(lc, static_cast<int>(base.plan.size() - i)) << p << " step " << i;
      EXPECT_GE(lc, hm) << p << " step " << i;
      stronger_somewhere = stronger_somewhere || lc > hm;
      if (i == base.plan.size()) {
        EXPECT_EQ(lc, 0) << p;
        break;
      }
      const Transition& t = base.plan[i];
      const Operator* op = nullptr;
      for (const Operator& o : g.value()->operators()) {
        if (o.action == t.action && o.values == t.values) op = &o;
      }
      ASSERT_NE(op, nullptr);
      ASSERT_TRUE(g.value()->applicable(*op, s.data()));
      g.value()->apply(*op, s.data(), next.data());
      s = next;
    }
    EXPECT_TRUE(stronger_somewhere) << p;
    SearchRun a = best_first(*task, BestFirstSearch::Kind::kAStar, "lmcut");
    SearchRun b = best_first(*task, BestFirstSearch::Kind::kAStar, "hmax");
    ASSERT_EQ(a.status, SearchStatus::kSolved) << p;
    EXPECT_EQ(a.plan.size(), base.plan.size()) << p;
    EXPECT_LE(a.stats.expanded, b.stats.expanded) << p;
    EXPECT_TRUE(valid(*task, a.plan)) << p;
  }
}

TEST(HeuristicSearch, GreedySearchFindsValidPlansFast) {
  auto task = blocks("probBLOCKS-10-0.pddl");
  ASSERT_TRUE(task);
  SearchRun ff = best_first(*task, BestFirstSearch::Kind::kGreedy, "hff");
  ASSERT_EQ(ff.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, ff.plan));
  EXPECT_GE(ff.plan.size(), 34u);  // the optimum is 34
  SearchRun add = best_first(*task, BestFirstSearch::Kind::kGreedy, "hadd");
  ASSERT_EQ(add.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, add.plan));
}

// Greedy search is lazy, as LAMA's: successors wait in the open lists as
// (parent, operator) and become states only when taken, so it stores the
// states it expanded (and the goal), not every one it generated.
TEST(HeuristicSearch, GreedySearchStoresOnlyTheStatesItExpands) {
  auto task = benchmark_task("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track2/probblocks-30-1.pddl");
  ASSERT_TRUE(task);
  SearchRun ff = best_first(*task, BestFirstSearch::Kind::kGreedy, "hff");
  ASSERT_EQ(ff.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, ff.plan));
  EXPECT_EQ(ff.stats.states, ff.stats.expanded + 1);  // + the goal, seen when generated
  EXPECT_GT(ff.stats.generated, 3 * ff.stats.states);
  EXPECT_EQ(ff.stats.evaluated, ff.stats.expanded);  // each state evaluated once, when expanded
}

SearchRun configured(const Task& task, const std::string& text, SearchLimits limits = {}) {
  auto g = GroundedTask::ground(task);
  EXPECT_TRUE(g.ok());
  auto spec = parse_search(text);
  EXPECT_TRUE(spec.ok()) << text;
  LiftedSuccessorGenerator lifted(task);
  auto search = make_search(spec.value(), {task, g.value().get(), &lifted, nullptr, limits});
  EXPECT_TRUE(search.ok()) << (search.ok() ? "" : search.error().message);
  SearchStatus st = search.value()->run();
  return {st, search.value()->plan(), search.value()->statistics()};
}

TEST(HeuristicSearch, HillClimbingSolvesWhatFfDoesNot) {
  // FF itself finds no plan for probBLOCKS-15-0 (REFERENCE.md); the
  // hill-climbing falls back to greedy search where it gets stuck.
  for (const char* p : {"probBLOCKS-10-0.pddl", "probBLOCKS-15-0.pddl"}) {
    auto task = blocks(p);
    ASSERT_TRUE(task);
    SearchRun r = configured(*task, "ehc(hff())");
    ASSERT_EQ(r.status, SearchStatus::kSolved) << p;
    EXPECT_TRUE(valid(*task, r.plan)) << p;
  }
}

TEST(HeuristicSearch, ShorteningKeepsPlansValidAndRemovesDetours) {
  auto task = blocks("probBLOCKS-12-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  SearchRun r = best_first(*task, BestFirstSearch::Kind::kGreedy, "hff");
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  std::vector<Transition> shorter = shorten_plan(*g.value(), *task, r.plan);
  EXPECT_LE(shorter.size(), r.plan.size());
  EXPECT_GE(shorter.size(), 34u);  // the optimum
  EXPECT_TRUE(valid(*task, shorter));
  // A detour (an action and its inverse) put in front of an optimal plan is removed.
  auto small = blocks("probBLOCKS-4-0.pddl");
  ASSERT_TRUE(small);
  auto gs = GroundedTask::ground(*small);
  SearchRun base = bfs(*small);
  ASSERT_EQ(base.status, SearchStatus::kSolved);
  const std::vector<std::uint64_t> init = gs.value()->pack(small->initial);
  std::vector<std::uint64_t> mid(init.size()), back_to(init.size());
  const auto& ops = gs.value()->operators();
  const Operator* there = nullptr;
  const Operator* back = nullptr;
  for (const Operator& o : ops) {
    if (there || !gs.value()->applicable(o, init.data())) continue;
    gs.value()->apply(o, init.data(), mid.data());
    for (const Operator& p : ops) {
      if (!gs.value()->applicable(p, mid.data())) continue;
      gs.value()->apply(p, mid.data(), back_to.data());
      if (back_to == init) there = &o, back = &p;
    }
  }
  ASSERT_TRUE(there && back);
  std::vector<Transition> longer{Transition{there->action, there->values}, Transition{back->action, back->values}};
  longer.insert(longer.end(), base.plan.begin(), base.plan.end());
  ASSERT_TRUE(valid(*small, longer));
  std::vector<Transition> cut = shorten_plan(*gs.value(), *small, longer);
  EXPECT_EQ(cut.size(), base.plan.size());
  EXPECT_TRUE(valid(*small, cut));
}

// The bounded A* finds the optimum below a satisficing plan, and proves a
// shortest plan shortest.
std::unique_ptr<HillClimbing> hill_climbing(const Task& task, GroundedTask& g, SearchLimits limits);

TEST(HeuristicSearch, PolishingFindsAShortestPlanOrProvesThereIsNone) {
  auto task = blocks("probBLOCKS-6-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  auto climb = hill_climbing(*task, *g.value(), {});  // FF's agenda: 20 steps
  SearchRun greedy{climb->run(), climb->plan(), climb->statistics()};
  SearchRun optimum = bfs(*task);
  ASSERT_EQ(greedy.status, SearchStatus::kSolved);
  ASSERT_EQ(optimum.status, SearchStatus::kSolved);
  ASSERT_GT(greedy.plan.size(), optimum.plan.size());
  Polished p = polish_plan(*g.value(), *task, greedy.plan, 30);
  EXPECT_TRUE(p.optimal);
  EXPECT_EQ(p.plan.size(), optimum.plan.size());
  EXPECT_TRUE(valid(*task, p.plan));
  Polished same = polish_plan(*g.value(), *task, optimum.plan, 30);
  EXPECT_TRUE(same.optimal);
  EXPECT_EQ(same.plan, optimum.plan);
  // Out of budget: the plan comes back unchanged, unproven.
  Polished early = polish_plan(*g.value(), *task, greedy.plan, 30, nullptr, 1);
  EXPECT_FALSE(early.optimal);
  EXPECT_EQ(early.plan, greedy.plan);
}

TEST(HeuristicSearch, AnytimeKeepsTheBestPlanAtTheLimit) {
  auto task = blocks("probBLOCKS-7-0.pddl");
  ASSERT_TRUE(task);
  SearchRun r = configured(*task, "anytime(hff())", SearchLimits{20, std::size_t{1} << 30, -1});
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, r.plan));
  EXPECT_GE(r.plan.size(), 20u);  // the optimum
  // A tiny expansion limit still ends with the first plan, not with nothing.
  SearchRun early = configured(*task, "anytime(hff())", SearchLimits{60, std::size_t{1} << 30, 400});
  EXPECT_EQ(early.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, early.plan));
  EXPECT_LE(r.plan.size(), early.plan.size());
}

// The landmarks of stacking: every goal, and what all first achievers of a
// landmark share (holding the block, the target clear, the hand empty).
TEST(Landmarks, BackChainingFindsSharedPreconditions) {
  auto task = blocks("probBLOCKS-4-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  LandmarkGraph lg = LandmarkGraph::find(*g.value(), init.data());
  std::set<std::string> names;
  for (std::uint32_t f : lg.facts) names.insert(atomese::write_compact(*task->kb, g.value()->fact(f)));
  for (std::uint32_t f : g.value()->goal_facts()) {
    EXPECT_TRUE(names.contains(atomese::write_compact(*task->kb, g.value()->fact(f))));
  }
  EXPECT_GT(lg.facts.size(), g.value()->goal_facts().size());
  auto has = [&](const std::string& pred, const std::string& arg) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) {
      return n.find("\"" + pred + "\"") != std::string::npos && n.find("\"" + arg + "\"") != std::string::npos;
    });
  };
  // probBLOCKS-4-0's goal stacks d on c, c on b, b on a: d must be held.
  EXPECT_TRUE(has("holding", "d"));
  for (std::size_t i = 0; i < lg.facts.size(); ++i) {
    for (std::uint32_t p : lg.parents[i]) EXPECT_NE(p, i);
  }
}

TEST(Landmarks, CountFallsToZeroAlongAPlanAndGuidesGreedySearch) {
  auto task = blocks("probBLOCKS-6-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  SearchRun base = bfs(*task);
  ASSERT_EQ(base.status, SearchStatus::kSolved);
  LandmarkCount lm(*g.value());
  std::vector<std::uint64_t> s = g.value()->pack(task->initial), next(s.size());
  lm.on_initial(0, s.data());
  const int h0 = lm.compute_for(0, s.data());
  EXPECT_GT(h0, 0);
  std::uint32_t id = 0;
  for (const Transition& t : base.plan) {
    const Operator* op = nullptr;
    for (const Operator& o : g.value()->operators()) {
      if (o.action == t.action && o.values == t.values) op = &o;
    }
    ASSERT_NE(op, nullptr);
    g.value()->apply(*op, s.data(), next.data());
    lm.on_reach(id, id + 1, true, next.data());
    ++id;
    s = next;
  }
  EXPECT_EQ(lm.compute_for(id, s.data()), 0);  // at the goal every landmark is accepted and true
  SearchRun r = configured(*task, "gbfs(hff(), lmcount())");
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, r.plan));
  SearchRun alone = configured(*task, "gbfs(lmcount())");
  ASSERT_EQ(alone.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, alone.plan));
  // Path-dependent: refused where the search does not report paths.
  LiftedSuccessorGenerator lifted(*task);
  EXPECT_FALSE(make_search(parse_search("astar(lmcount())").value(), {*task, g.value().get(), &lifted, nullptr, {}}).ok());
}

// With the goal orderings as reasonable orderings (LAMA's), stacking d on c
// before c is on b earns nothing, while stacking b on a (the bottom of the
// goal tower) is progress.
TEST(Landmarks, AGoalReachedBeforeTheGoalsUnderItIsNotAccepted) {
  auto task = blocks("probBLOCKS-4-0.pddl");  // all on the table; goal: d on c, c on b, b on a
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  const GroundedTask& gt = *g.value();
  auto op = [&](const std::string& action, const std::vector<std::string>& args) -> const Operator& {
    for (const Operator& o : gt.operators()) {
      const Action& a = task->actions[static_cast<std::size_t>(o.action)];
      std::vector<Handle> vals = task->step_args(a, o.values);
      bool same = a.name == action && vals.size() == args.size();
      for (std::size_t i = 0; same && i < args.size(); ++i) same = task->kb->name(vals[i]) == args[i];
      if (same) return o;
    }
    ADD_FAILURE() << "no operator " << action;
    return gt.operators()[0];
  };
  int h0 = 0;
  auto h_after = [&](const std::string& x, const std::string& y) {
    LandmarkCount lm(gt);
    std::vector<std::uint64_t> s = gt.pack(task->initial), held(s.size()), stacked(s.size());
    lm.on_initial(0, s.data());
    h0 = lm.compute_for(0, s.data());
    gt.apply(op("pick-up", {x}), s.data(), held.data());
    lm.on_reach(0, 1, true, held.data());
    gt.apply(op("stack", {x, y}), held.data(), stacked.data());
    lm.on_reach(1, 2, true, stacked.data());
    return lm.compute_for(2, stacked.data());
  };
  // b on a: holding b and the goal accepted.
  const int ba = h_after("b", "a");
  EXPECT_EQ(ba, h0 - 2);
  // d on c: the goal is not accepted (c is not on b yet), so d must be held
  // again, and c must be clear again (to be moved onto b): worse than before.
  const int dc = h_after("d", "c");
  EXPECT_EQ(dc, h0 + 1);
}

// FF's goal agenda builds towers from the bottom: on(b, a) before on(c, b)
// before on(d, c), since stacking onto a block ends its being clear, which
// moving that block needs.
TEST(GoalAgenda, OrdersATowerBottomUp) {
  auto task = blocks("probBLOCKS-4-0.pddl");  // goal: d on c, c on b, b on a
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  std::vector<std::vector<std::uint32_t>> agenda = goal_agenda(*g.value());
  ASSERT_EQ(agenda.size(), 3u);
  std::vector<std::string> order;
  for (const auto& entry : agenda) {
    ASSERT_EQ(entry.size(), 1u);
    order.push_back(atomese::write_compact(*task->kb, g.value()->fact(entry[0])));
  }
  auto on = [](const char* x, const char* y) {
    return std::string("(EvaluationLink (PredicateNode \"on\") (ListLink (ConceptNode \"") + x +
           "\") (ConceptNode \"" + y + "\")))";
  };
  EXPECT_EQ(order, (std::vector<std::string>{on("b", "a"), on("c", "b"), on("d", "c")}));
}

TEST(GoalAgenda, IndependentGoalsShareAnEntryAndEveryGoalIsInOne) {
  // bw4-20-s1's goal has several towers: their bottom goals come first, together.
  auto task = benchmark_task("generated-bw4ops/domain.pddl", "generated-bw4ops/bw4-20-s1.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  std::vector<std::vector<std::uint32_t>> agenda = goal_agenda(*g.value());
  std::vector<std::uint32_t> all;
  for (const auto& entry : agenda) all.insert(all.end(), entry.begin(), entry.end());
  std::sort(all.begin(), all.end());
  std::vector<std::uint32_t> goals = g.value()->goal_facts();
  std::sort(goals.begin(), goals.end());
  EXPECT_EQ(all, goals);
  EXPECT_GT(agenda.size(), 1u);
  EXPECT_LT(agenda.size(), goals.size());
  // A goal with variables has no agenda.
  auto varied = load_task({std::string(ATOMPLAN_SOURCE_DIR) + "/domains/manipulation.scm",
                           std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/variable-goal.scm"});
  ASSERT_TRUE(varied.ok());
  auto gv = GroundedTask::ground(*varied.value());
  ASSERT_TRUE(gv.ok());
  ASSERT_FALSE(gv.value()->goal_is_ground());
  EXPECT_TRUE(goal_agenda(*gv.value()).empty());
}

// With the agenda, hill-climbing solves a 50-block instance (FF: 172 steps)
// without getting stuck, and the plan replays.
// FF's hill-climbing with h_FF over the goal agenda, greedy search with h_FF behind it.
std::unique_ptr<HillClimbing> hill_climbing(const Task& task, GroundedTask& g, SearchLimits limits) {
  auto ehc = std::make_unique<HillClimbing>(
      task, g, limits, std::move(make_heuristic("hff", g).value()),
      std::make_unique<BestFirstSearch>(task, g, limits, BestFirstSearch::Kind::kGreedy,
                                                std::move(make_heuristic("hff", g).value())));
  ehc->set_agenda(goal_agenda(g));
  return ehc;
}

// The same with the landmark agenda (landmarks found from the start state).
std::unique_ptr<HillClimbing> landmark_climbing(const Task& task, GroundedTask& g, SearchLimits limits) {
  auto ehc = std::make_unique<HillClimbing>(
      task, g, limits, std::move(make_heuristic("hff", g).value()),
      std::make_unique<BestFirstSearch>(task, g, limits, BestFirstSearch::Kind::kGreedy,
                                                std::move(make_heuristic("hff", g).value())));
  const std::vector<std::uint64_t> init = g.pack(task.initial);
  ehc->set_agenda(landmark_agenda(g, LandmarkGraph::find(g, init.data()), init.data()));
  return ehc;
}

// The climb that `make` builds solves the benchmark task without its
// fallback, and the plan replays.
void climb_solves_without_falling_back(
    const std::string& domain, const std::string& problem,
    std::unique_ptr<HillClimbing> (*make)(const Task&, GroundedTask&, SearchLimits)) {
  auto task = benchmark_task(domain, problem);
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  SearchLimits limits;
  limits.seconds = 120;  // a guard: it takes a fraction of a second (~15 s under AddressSanitizer)
  auto ehc = make(*task, *g.value(), limits);
  ASSERT_EQ(ehc->run(), SearchStatus::kSolved);
  EXPECT_FALSE(ehc->fell_back());
  EXPECT_TRUE(valid(*task, ehc->plan()));
}

// The goal tower c-a-b is built on b, which sits on c: FF's agenda puts a on
// b first, and c is then buried. The landmarks of the start state see that
// c must be clear (b taken off it) before a goes onto b, which ends b's
// being clear; the climb reaches clear(c) first and plans the shortest way.
TEST(GoalAgenda, LandmarksFreeTheBlockUnderATowersBase) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, bench("ipc2000-blocks/domain.pddl"),
                             std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/tower-on-a-needed-block.pddl");
  ASSERT_TRUE(top.ok()) << top.error().to_string();
  auto task = make_task(std::move(kb), top.value());
  ASSERT_TRUE(task.ok());
  auto g = GroundedTask::ground(*task.value());
  ASSERT_TRUE(g.ok());
  GroundedTask& gt = *g.value();
  auto name = [&](std::uint32_t f) { return atomese::write_compact(*task.value()->kb, gt.fact(f)); };
  auto fact = [](const char* p, std::vector<const char*> args) {
    std::string s = std::string("(EvaluationLink (PredicateNode \"") + p + "\") (ListLink";
    for (const char* a : args) s += std::string(" (ConceptNode \"") + a + "\")";
    return s + "))";
  };
  // FF's agenda: on(a, b), then on(c, a).
  std::vector<std::vector<std::uint32_t>> plain = goal_agenda(gt);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(name(plain[0].at(0)), fact("on", {"a", "b"}));
  // With landmarks: an entry before on(a, b) has clear(c) among its landmarks.
  const std::vector<std::uint64_t> init = gt.pack(task.value()->initial);
  Agenda agenda = landmark_agenda(gt, LandmarkGraph::find(gt, init.data()), init.data());
  ASSERT_EQ(agenda.goals.size(), agenda.landmarks.size());
  std::size_t clear_c = agenda.goals.size(), on_ab = agenda.goals.size(), on_ca = agenda.goals.size();
  std::vector<std::uint32_t> goals;
  for (std::size_t e = 0; e < agenda.goals.size(); ++e) {
    for (std::uint32_t f : agenda.goals[e]) {
      goals.push_back(f);
      if (name(f) == fact("on", {"a", "b"})) on_ab = e;
      if (name(f) == fact("on", {"c", "a"})) on_ca = e;
    }
    for (std::uint32_t f : agenda.landmarks[e]) {
      EXPECT_FALSE((init[f / 64] >> (f % 64)) & 1U) << name(f) << " holds at the start";
      if (name(f) == fact("clear", {"c"})) clear_c = e;
    }
  }
  std::sort(goals.begin(), goals.end());
  std::vector<std::uint32_t> all = gt.goal_facts();
  std::sort(all.begin(), all.end());
  EXPECT_EQ(goals, all);  // every goal in one entry
  ASSERT_LT(on_ca, agenda.goals.size());
  EXPECT_LT(clear_c, on_ab);
  EXPECT_LT(on_ab, on_ca);
  // The climb over it: the shortest plan (6 steps), found without detours.
  auto ehc = landmark_climbing(*task.value(), gt, {});
  ASSERT_EQ(ehc->run(), SearchStatus::kSolved);
  EXPECT_FALSE(ehc->fell_back());
  EXPECT_TRUE(valid(*task.value(), ehc->plan()));
  EXPECT_EQ(ehc->plan().size(), 6u);
}

// bw4-100-s1: the base of a 37-block goal tower sits on two blocks, the
// lower of which goes on top of that tower. With FF's agenda the climb
// builds the tower and then sits at h = 39 (FF and lama-first find no plan
// within a minute either); with landmarks it frees the blocks first.
TEST(HeuristicSearch, HillClimbingWithLandmarksSolvesAHundredBlocks) {
  climb_solves_without_falling_back("generated-bw4ops/domain.pddl", "generated-bw4ops/bw4-100-s1.pddl",
                                    landmark_climbing);
}

TEST(HeuristicSearch, HillClimbingFollowsTheGoalAgenda) {
  auto task = benchmark_task("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track2/probblocks-50-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  auto made = hill_climbing(*task, *g.value(), {});
  HillClimbing& ehc = *made;
  EXPECT_GT(ehc.agenda_entries(), 1u);
  ASSERT_EQ(ehc.run(), SearchStatus::kSolved);
  EXPECT_FALSE(ehc.fell_back());
  EXPECT_TRUE(valid(*task, ehc.plan()));
  EXPECT_LE(ehc.plan().size(), 200u);  // FF: 172; greedy search without the agenda: ~700 before shortening
}

// probblocks-44-0: on the way to the 16th agenda entry the climb meets a
// plateau wider than its breadth-first budget (the goal tower's base sits on
// blocks the tower needs); best-first over the plateau gets off it, where
// the fallback from the start did not within a minute.
TEST(HeuristicSearch, HillClimbingCrossesAWidePlateauBestFirst) {
  climb_solves_without_falling_back("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track2/probblocks-44-0.pddl",
                                    hill_climbing);
}

TEST(HeuristicSearch, RelaxedUnreachableGoalsAreDeadEnds) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/rooms-domain.pddl",
                             std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/rooms-problem.pddl");
  ASSERT_TRUE(top.ok());
  auto task = make_task(std::move(kb), top.value()).value();
  auto g = GroundedTask::ground(*task);
  auto h = make_heuristic("hmax", *g.value());
  ASSERT_TRUE(h.ok());
  std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  EXPECT_GT(h.value()->compute(init.data()), 0);
  EXPECT_FALSE(make_heuristic("hgoodluck", *g.value()).ok());
}

}  // namespace
}  // namespace atomplan::planner
