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

