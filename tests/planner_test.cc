// The planner on the paper's task and on small problems, with every plan
// checked by an independent replay of the manipulation semantics (plain C++
// over names, no matcher).
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <random>
#include <set>

#include "atomese/writer.h"
#include "planner/heuristics/registry.h"
#include "planner/analysis/perimeter.h"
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
#include "planner/task/successors.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/diagnose.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;

std::string src(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/" + p; }
std::string domain() { return src("domains/manipulation.scm"); }

std::shared_ptr<Task> load(const std::vector<std::string>& files) {
  auto t = load_task(files);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().to_string());
  return t.ok() ? t.value() : nullptr;
}

struct Outcome {
  SearchStatus status;
  std::vector<Transition> plan;
  SearchStatistics stats;
};

Outcome solve(const Task& task, const std::string& algo, SearchLimits limits = {}) {
  LiftedSuccessorGenerator gen(task);
  std::unique_ptr<SearchAlgorithm> s;
  std::unique_ptr<GroundedTask> grounded;
  ObjectSymmetries symmetries;
  if (algo == "paper") {
    s = std::make_unique<PaperSearch>(task, gen, limits);
  } else if (algo == "grounded" || algo == "grounded+symmetry") {
    auto g = GroundedTask::ground(task);
    EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().message);
    if (!g.ok()) return {SearchStatus::kInProgress, {}, {}};
    grounded = std::move(g.value());
    symmetries = ObjectSymmetries::find(task, *grounded);
    s = std::make_unique<GroundedBreadthFirstSearch>(task, *grounded, limits,
                                                     algo == "grounded" ? nullptr : &symmetries);
  } else {
    s = std::make_unique<BreadthFirstSearch>(task, gen, limits);
  }
  SearchStatus st = s->run();
  return {st, s->plan(), s->statistics()};
}

// The manipulation semantics (pickup, place, stack, unstack), replayed over names.
class ManipulationReplay {
 public:
  explicit ManipulationReplay(const Task& t) : t_(t) {
    const auto& kb = *t.kb;
    for (Handle f : t.static_facts) {
      if (kb.type(f) == types::kInheritanceLink) {
        std::string what(kb.name(kb.outgoing(f)[1]));
        if (what == "object") objects_.insert(name(kb.outgoing(f)[0]));
        if (what == "fixed-object") fixed_.insert(name(kb.outgoing(f)[0]));
      }
    }
    for (Handle f : t.initial) {
      auto out = kb.outgoing(f);
      std::string pred(kb.name(out[0]));
      if (pred == "on") on_[name(kb.outgoing(out[1])[0])] = name(kb.outgoing(out[1])[1]);
      if (pred == "clear") clear_.insert(name(out[1]));
      if (pred == "in-hand") held_ = name(out[1]);
      if (pred == "hand-free") hand_free_ = true;
    }
  }

  // Returns "" if the step is legal (and applies it), else what is wrong.
  std::string step(const std::string& action, const std::vector<std::string>& a) {
    if (a.size() != 2) return action + ": expected 2 arguments";
    const std::string &x = a[0], &y = a[1];
    if (action == "pickup") {
      if (!objects_.count(x) || !fixed_.count(y) || !clear_.count(x) || on_[x] != y || !hand_free_) return "pickup " + x;
      on_.erase(x), clear_.erase(x), hand_free_ = false, held_ = x;
    } else if (action == "unstack") {
      if (!objects_.count(x) || !objects_.count(y) || !clear_.count(x) || on_[x] != y || !hand_free_) return "unstack " + x;
      on_.erase(x), clear_.erase(x), clear_.insert(y), hand_free_ = false, held_ = x;
    } else if (action == "place") {
      if (held_ != x || !fixed_.count(y)) return "place " + x;
      on_[x] = y, clear_.insert(x), hand_free_ = true, held_.clear();
    } else if (action == "stack") {
      if (held_ != x || !objects_.count(y) || !clear_.count(y)) return "stack " + x + " " + y;
      on_[x] = y, clear_.insert(x), clear_.erase(y), hand_free_ = true, held_.clear();
    } else {
      return "unknown action " + action;
    }
    return "";
  }
  std::string on(const std::string& x) const {
    auto it = on_.find(x);
    return it == on_.end() ? "" : it->second;
  }
  bool anything_on(const std::string& y) const {
    for (const auto& [a, b] : on_) {
      if (b == y) return true;
    }
    return false;
  }

  // Replays the whole plan; "" if every step is legal.
  std::string replay(const std::vector<Transition>& plan) {
    for (const Transition& tr : plan) {
      const Action& act = t_.actions[static_cast<std::size_t>(tr.action)];
      std::vector<std::string> args;
      for (Handle h : t_.step_args(act, tr.values)) args.push_back(name(h));
      std::string e = step(act.name, args);
      if (!e.empty()) return "illegal step: " + e;
    }
    return "";
  }

 private:
  std::string name(Handle h) const { return std::string(t_.kb->name(h)); }
  const Task& t_;
  std::set<std::string> objects_, fixed_, clear_;
  std::map<std::string, std::string> on_;
  std::string held_;
  bool hand_free_ = false;
};

TEST(PaperTask, BreadthFirstFindsTheOptimalTenStepPlan) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  EXPECT_EQ(task->actions.size(), 4u);
  Outcome o = solve(*task, "bfs");
  ASSERT_EQ(o.status, SearchStatus::kSolved);
  EXPECT_EQ(o.plan.size(), 10u);
  ManipulationReplay r(*task);
  EXPECT_EQ(r.replay(o.plan), "");
  EXPECT_EQ(r.on("SnapRing1"), "workbench");
  EXPECT_EQ(r.on("BearingSleeve1"), "SnapRing1");
  EXPECT_EQ(r.on("RecirculatingBallSleeve"), "BearingSleeve1");
  EXPECT_EQ(r.on("BearingSleeve2"), "RecirculatingBallSleeve");
  EXPECT_EQ(r.on("SnapRing2"), "BearingSleeve2");
  EXPECT_EQ(task->step_text(task->actions[static_cast<std::size_t>(o.plan[0].action)], o.plan[0].values),
            R"((unstack (ConceptNode "SnapRing1") (ConceptNode "SnapRing2")))");
}

TEST(PaperTask, ThePaperSearchReproducesTheOptimalLengthOnSmallerTasks) {
  for (const char* p : {"tests/data/two-blocks.scm", "tests/data/three-blocks.scm"}) {
    auto task = load({domain(), src(p)});
    ASSERT_TRUE(task);
    Outcome bfs = solve(*task, "bfs");
    Outcome paper = solve(*task, "paper");
    ASSERT_EQ(bfs.status, SearchStatus::kSolved) << p;
    ASSERT_EQ(paper.status, SearchStatus::kSolved) << p;
    EXPECT_EQ(paper.plan.size(), bfs.plan.size()) << p;
    EXPECT_EQ(ManipulationReplay(*task).replay(paper.plan), "") << p;
    EXPECT_EQ(ManipulationReplay(*task).replay(bfs.plan), "") << p;
    // The tree search without duplicate detection expands more.
    EXPECT_GE(paper.stats.generated, bfs.stats.generated) << p;
  }
}

TEST(PaperTask, ThePaperSearchOnThePaperTaskIsBoundedByItsLimits) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  Outcome o = solve(*task, "paper", SearchLimits{60, std::size_t{1} << 32, 2000});
  EXPECT_EQ(o.status, SearchStatus::kExpansionLimit);
  EXPECT_EQ(o.stats.expanded, 2000);
  EXPECT_TRUE(o.plan.empty());
}

TEST(Goals, VariablesAndAbsence) {
  auto task = load({domain(), src("tests/data/variable-goal.scm")});
  ASSERT_TRUE(task);
  Outcome o = solve(*task, "bfs");
  ASSERT_EQ(o.status, SearchStatus::kSolved);
  // Unstack B from A and put it on the workbench: two steps.
  EXPECT_EQ(o.plan.size(), 2u);
  ManipulationReplay r(*task);
  EXPECT_EQ(r.replay(o.plan), "");
  EXPECT_FALSE(r.anything_on("A"));
  EXPECT_EQ(r.on("B"), "workbench");
}

// Breadth-first search expands a layer's states most goal facts first: of
// the three states one step away, the one where A is already clear (B in the
// hand) goes first, and its successor is the goal. Both engines expand the
// start and that state only (in the order reached: four).
TEST(Goals, BreadthFirstExpandsTheStatesHoldingMoreGoalFactsFirst) {
  auto task = load({domain(), src("tests/data/layer-order.scm")});
  ASSERT_TRUE(task);
  for (const char* engine : {"bfs", "grounded"}) {
    Outcome o = solve(*task, engine);
    ASSERT_EQ(o.status, SearchStatus::kSolved) << engine;
    EXPECT_EQ(o.plan.size(), 2u) << engine;
    EXPECT_EQ(o.stats.expanded, 2) << engine;
    EXPECT_EQ(ManipulationReplay(*task).replay(o.plan), "") << engine;
  }
}

TEST(Goals, ExhaustedSearchProvesUnsolvable) {
  auto task = load({domain(), src("tests/data/impossible-cycle.scm")});
  ASSERT_TRUE(task);
  EXPECT_TRUE(diagnose(*task).empty());
  Outcome o = solve(*task, "bfs");
  EXPECT_EQ(o.status, SearchStatus::kUnsolvable);
  // Both on the table, A held, B held, A on B, B on A.
  EXPECT_EQ(o.stats.states, 5);
}

TEST(Goals, LimitsEndTheSearch) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  Outcome o = solve(*task, "bfs", SearchLimits{60, std::size_t{1} << 32, 100});
  EXPECT_EQ(o.status, SearchStatus::kExpansionLimit);
  Outcome t = solve(*task, "bfs", SearchLimits{0.0, std::size_t{1} << 32, -1});
  EXPECT_EQ(t.status, SearchStatus::kTimeLimit);
}

// Whether `why` holds a reason of `kind` whose message contains `text`.
bool has_reason(const std::vector<Reason>& why, Reason::Kind kind, const std::string& text) {
  return std::any_of(why.begin(), why.end(),
                     [&](const Reason& r) { return r.kind == kind && r.message.find(text) != std::string::npos; });
}
std::string describe(const std::vector<Reason>& why) {
  std::string s;
  for (const Reason& r : why) s += "[" + std::to_string(static_cast<int>(r.kind)) + "] " + r.message + "\n";
  return s;
}

TEST(Diagnosis, ContradictoryFacts) {
  auto task = load({domain(), src("tests/data/contradictions.scm")});
  ASSERT_TRUE(task);
  std::vector<Reason> why = diagnose(*task);
  using K = Reason::Kind;
  EXPECT_TRUE(has_reason(why, K::kContradictoryFacts, R"((ConceptNode "A") is on both)")) << describe(why);
  EXPECT_TRUE(has_reason(why, K::kContradictoryFacts, R"((ConceptNode "B") is on itself)")) << describe(why);
  EXPECT_TRUE(has_reason(why, K::kContradictoryFacts, "a cycle of on")) << describe(why);
  EXPECT_TRUE(has_reason(why, K::kContradictoryFacts, "in-hand holds for both")) << describe(why);
}

TEST(Diagnosis, GoalNamesUnknownObjectsAndUnreachablePredicates) {
  auto task = load({domain(), src("tests/data/unknown-goal.scm")});
  ASSERT_TRUE(task);
  std::vector<Reason> why = diagnose(*task);
  EXPECT_TRUE(has_reason(why, Reason::Kind::kUnknownObject, R"(names (ConceptNode "Ghost"))")) << describe(why);
  EXPECT_TRUE(has_reason(why, Reason::Kind::kGoalNeverAdded, "painted")) << describe(why);
  EXPECT_FALSE(std::any_of(why.begin(), why.end(), is_contradiction)) << describe(why);
}

TEST(Domains, ANewDomainIsJustAtomese) {
  auto task = load({src("tests/data/lights-domain.scm"), src("tests/data/lights-problem.scm")});
  ASSERT_TRUE(task);
  EXPECT_EQ(task->actions.size(), 2u);
  Outcome o = solve(*task, "bfs");
  ASSERT_EQ(o.status, SearchStatus::kSolved);
  // switch-on hall, walk to kitchen, walk to pantry, switch-on pantry.
  EXPECT_EQ(o.plan.size(), 4u);
  std::vector<PlanStep> steps;
  for (const Transition& t : o.plan) {
    const Action& a = task->actions[static_cast<std::size_t>(t.action)];
    steps.push_back(PlanStep{a.name, task->step_args(a, t.values), 0});
  }
  EXPECT_TRUE(validate_plan(*task, steps).valid);
}

TEST(Validate, AcceptsGoodPlansAndNamesTheFailingPrecondition) {
  auto task = load({domain(), src("tests/data/two-blocks.scm")});
  ASSERT_TRUE(task);
  std::string good = R"(
(unstack (ConceptNode "B") (ConceptNode "A"))
(place (ConceptNode "B") (ConceptNode "workbench"))
(pickup (ConceptNode "A") (ConceptNode "RedBin"))
(stack (ConceptNode "A") (ConceptNode "B")))";
  auto plan = parse_plan(*task, good, "good.plan");
  ASSERT_TRUE(plan.ok()) << plan.error().to_string();
  ValidationReport r = validate_plan(*task, plan.value());
  EXPECT_TRUE(r.valid) << r.message;

  std::string bad = "(pickup (ConceptNode \"A\") (ConceptNode \"RedBin\"))\n";
  auto bad_plan = parse_plan(*task, bad, "bad.plan");
  ASSERT_TRUE(bad_plan.ok());
  ValidationReport rb = validate_plan(*task, bad_plan.value());
  EXPECT_FALSE(rb.valid);
  EXPECT_NE(rb.message.find("step 1"), std::string::npos) << rb.message;
  EXPECT_NE(rb.message.find("clear"), std::string::npos) << rb.message;

  std::string short_plan = "(unstack (ConceptNode \"B\") (ConceptNode \"A\"))\n";
  ValidationReport rs = validate_plan(*task, parse_plan(*task, short_plan, "s.plan").value());
  EXPECT_FALSE(rs.valid);
  EXPECT_NE(rs.message.find("goal does not hold"), std::string::npos) << rs.message;

  auto unknown = parse_plan(*task, "\n(fly (ConceptNode \"A\"))", "u.plan");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().line, 2);
}

// The grounded engine runs the same breadth-first search on packed states:
// it must find plans of the same (optimal) length, with the same effort.
TEST(GroundedEngine, SamePlansAsTheLiftedEngine) {
  for (std::vector<std::string> files :
       {std::vector<std::string>{domain(), src("examples/paper-assembly/problem.scm")},
        {domain(), src("tests/data/three-blocks.scm")},
        {domain(), src("tests/data/variable-goal.scm")},
        {src("tests/data/lights-domain.scm"), src("tests/data/lights-problem.scm")}}) {
    auto task = load(files);
    ASSERT_TRUE(task);
    Outcome lifted = solve(*task, "bfs");
    Outcome grounded = solve(*task, "grounded");
    ASSERT_EQ(grounded.status, SearchStatus::kSolved) << files[1];
    EXPECT_EQ(grounded.plan.size(), lifted.plan.size()) << files[1];
    EXPECT_EQ(grounded.stats.expanded, lifted.stats.expanded) << files[1];
    std::vector<PlanStep> steps;
    for (const Transition& t : grounded.plan) {
      const Action& a = task->actions[static_cast<std::size_t>(t.action)];
      steps.push_back(PlanStep{a.name, task->step_args(a, t.values), 0});
    }
    EXPECT_TRUE(validate_plan(*task, steps).valid) << files[1];
  }
  auto cycle = load({domain(), src("tests/data/impossible-cycle.scm")});
  ASSERT_TRUE(cycle);
  EXPECT_EQ(solve(*cycle, "grounded").status, SearchStatus::kUnsolvable);
}

TEST(GroundedEngine, GroundsThePaperTaskIntoOperators) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  // pickup and place: 5 objects x 6 surfaces; stack and unstack: 5 x 4
  // objects. X on X is reachable in the delete relaxation, though never in a
  // real state: h^2 finds its preconditions mutex (X held and X clear), and
  // those 10 operators go.
  std::map<std::string, int> per_action;
  for (const Operator& op : g.value()->operators()) ++per_action[task->actions[static_cast<std::size_t>(op.action)].name];
  EXPECT_EQ(per_action, (std::map<std::string, int>{{"pickup", 30}, {"place", 30}, {"stack", 20}, {"unstack", 20}}));
  EXPECT_EQ(g.value()->pruned_operators(), 10U);
  for (const Operator& op : g.value()->operators()) {
    EXPECT_NE(op.values.front(), op.values.back()) << task->actions[static_cast<std::size_t>(op.action)].name;
  }
  for (const Operator& op : g.value()->operators()) {
    EXPECT_FALSE(op.pre.empty());
    EXPECT_FALSE(op.add.empty());
  }
}

TEST(GroundedEngine, TooManyOperatorsIsAnErrorNotAnExplosion) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task, 50);  // the task needs 110
  ASSERT_FALSE(g.ok());
  EXPECT_NE(g.error().message.find("more than 50 operators"), std::string::npos) << g.error().message;
  EXPECT_TRUE(GroundedTask::ground(*task, 110).ok());
}

TEST(GroundedEngine, DomainsItCannotExpressAreRefused) {
  auto task = load({src("tests/data/choice-domain.scm"), src("tests/data/lights-problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_FALSE(g.ok());
  EXPECT_NE(g.error().message.find("ChoiceLink"), std::string::npos);
  EXPECT_EQ(solve(*task, "bfs").status, SearchStatus::kSolved);  // the lifted engine still plans
}

TEST(Symmetry, TheEmptyBinsOfThePaperTaskAreInterchangeable) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  ObjectSymmetries sym = ObjectSymmetries::find(*task, *g.value());
  const std::vector<std::vector<Handle>> classes = sym.classes();
  ASSERT_EQ(classes.size(), 1u);
  std::set<std::string> names;
  for (Handle h : classes[0]) names.insert(std::string(task->kb->name(h)));
  // The workbench is in the goal; the objects are in the goal; the five bins are alike.
  EXPECT_EQ(names, (std::set<std::string>{"BlueBin", "GreenBin", "PurpleBin", "RedBin", "YellowBin"}));
}

TEST(Symmetry, CanonicalFormsMergeSymmetricStatesOnly) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  ObjectSymmetries sym = ObjectSymmetries::find(*task, *g.value());
  const AtomSpace& kb = *task->kb;
  auto canon = [&](State s) {
    std::sort(s.begin(), s.end());
    std::vector<std::uint64_t> bits = g.value()->pack(s), out(sym.key_words());
    sym.canonicalize(bits.data(), out.data());
    return out;
  };
  Handle on = kb.find_node(types::kPredicateNode, "on");
  auto on_fact = [&](const char* x, const char* y) {
    std::vector<Handle> pair{kb.find_node(types::kConceptNode, x), kb.find_node(types::kConceptNode, y)};
    Handle list = task->kb->table().find_link(types::kListLink, pair);
    return task->kb->table().find_link(types::kEvaluationLink, std::vector<Handle>{on, list});
  };
  Handle a = on_fact("SnapRing1", "PurpleBin"), b = on_fact("SnapRing1", "YellowBin");
  Handle c = on_fact("SnapRing2", "PurpleBin"), w = on_fact("SnapRing1", "workbench");
  ASSERT_TRUE(a && b && c && w);
  EXPECT_EQ(canon({a}), canon({b}));        // the same object in either empty bin
  EXPECT_NE(canon({a}), canon({c}));        // different objects
  EXPECT_NE(canon({a}), canon({w}));        // the workbench is not a bin
  EXPECT_EQ(canon({a, on_fact("SnapRing2", "YellowBin")}), canon({b, c}));  // swapped bins
  EXPECT_NE(canon({a, c}), canon({b, c}));  // together vs apart
}

TEST(Symmetry, ByteTablesGiveTheKeysOfTheBitByBitReference) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  ObjectSymmetries fast = ObjectSymmetries::find(*task, *g.value());
  ObjectSymmetries reference = ObjectSymmetries::find(*task, *g.value(), /*byte_tables=*/false);
  ASSERT_EQ(fast.key_words(), reference.key_words());
  std::mt19937_64 rng(7);
  std::vector<std::uint64_t> bits(g.value()->words()), a(fast.key_words()), b(fast.key_words());
  const std::size_t n = g.value()->num_facts();
  for (int round = 0; round < 2000; ++round) {
    for (auto& w : bits) w = rng() & rng();  // sparse, like real states
    if (n % 64 != 0) bits.back() &= (std::uint64_t{1} << (n % 64)) - 1;
    fast.canonicalize(bits.data(), a.data());
    reference.canonicalize(bits.data(), b.data());
    ASSERT_EQ(a, b) << "round " << round;
  }
}

// The paper task, ground, with its interchangeable objects (the bins).
struct SymmetricPaperTask {
  SymmetricPaperTask() : task(load({domain(), src("examples/paper-assembly/problem.scm")})) {
    if (!task) return;
    auto g = GroundedTask::ground(*task);
    if (!g.ok()) return;
    grounded = std::move(g.value());
    symmetries = ObjectSymmetries::find(*task, *grounded);
  }
  bool ok() const { return task && grounded; }
  std::shared_ptr<Task> task;
  std::unique_ptr<GroundedTask> grounded;
  ObjectSymmetries symmetries;
};

TEST(Symmetry, KeysFromTheParentAgreeWithKeysFromScratch) {
  // A random walk through the paper task: after every step that leaves the
  // class facts alone, the key built from the parent's signatures is the key.
  const SymmetricPaperTask paper;
  ASSERT_TRUE(paper.ok());
  const std::shared_ptr<Task>& task = paper.task;
  const GroundedTask& gt = *paper.grounded;
  const ObjectSymmetries& sym = paper.symmetries;
  const std::size_t words = gt.words(), kw = sym.key_words();
  std::vector<std::uint64_t> state = gt.pack(task->initial), next(words), parent_key(kw), key(kw), stepped(kw);
  std::mt19937_64 rng(3);
  std::vector<std::uint32_t> ops;
  int kept = 0, moved = 0;
  for (int step = 0; step < 3000; ++step) {
    gt.applicable_operators(state.data(), ops);
    ASSERT_FALSE(ops.empty());
    const std::uint32_t o = ops[rng() % ops.size()];
    gt.apply(o, state.data(), next.data());
    sym.canonicalize(state.data(), parent_key.data());
    sym.canonicalize(next.data(), key.data());
    if (sym.keeps_signatures(o)) {
      sym.canonicalize_from(next.data(), parent_key.data() + words, stepped.data());
      ASSERT_EQ(stepped, key) << "step " << step;
      ++kept;
    } else {
      ASSERT_TRUE(sym.steps_one(o)) << "step " << step;  // one bin's facts change
      sym.canonicalize_step(next.data(), sym.gather(state.data()), parent_key.data() + words, o, stepped.data());
      ASSERT_EQ(stepped, key) << "step " << step;
      ++moved;
    }
    state = next;
  }
  EXPECT_GT(kept, 100);   // stack and unstack
  EXPECT_GT(moved, 100);  // pick from a bin, place into one
}

TEST(Symmetry, OneSignatureReplacedGivesTheKeyFromScratch) {
  // Every operator of the paper task from many random states (not only
  // reachable ones): where it changes one bin's facts, the key from the
  // parent's with that bin's signature replaced is the key from scratch.
  const SymmetricPaperTask paper;
  ASSERT_TRUE(paper.ok());
  const GroundedTask& gt = *paper.grounded;
  const ObjectSymmetries& sym = paper.symmetries;
  const std::size_t words = gt.words(), kw = sym.key_words(), n = gt.num_facts();
  std::vector<std::uint64_t> state(words), next(words), parent_key(kw), key(kw), stepped(kw);
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int round = 0; round < 300; ++round) {
    for (auto& w : state) w = rng() & rng() & rng();
    if (n % 64 != 0) state.back() &= (std::uint64_t{1} << (n % 64)) - 1;
    sym.canonicalize(state.data(), parent_key.data());
    for (std::uint32_t o = 0; o < gt.operators().size(); ++o) {
      if (!sym.steps_one(o)) continue;
      gt.apply(o, state.data(), next.data());
      sym.canonicalize(next.data(), key.data());
      sym.canonicalize_step(next.data(), sym.gather(state.data()), parent_key.data() + words, o, stepped.data());
      ASSERT_EQ(stepped, key) << "round " << round << ", operator " << o;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(Mutexes, NoReachableStateHoldsAMutexPairAndTheHandsAreFound) {
  // Every state reachable in the three-blocks task (enumerated): no pair of
  // its facts is mutex. And the pairs that only the physics rules out are:
  // an object in the hand while the hand is free, two objects in the hand,
  // an object on two things.
  auto task = load({domain(), src("tests/data/three-blocks.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  const GroundedTask& gt = *g.value();
  const std::vector<std::uint64_t> init = gt.pack(task->initial);
  const FactMutexes mutexes = FactMutexes::compute(gt, init.data());
  ASSERT_TRUE(mutexes.computed());
  std::set<std::vector<std::uint64_t>> seen{init};
  std::vector<std::vector<std::uint64_t>> open{init};
  std::vector<std::uint64_t> next(gt.words());
  std::set<std::pair<std::uint32_t, std::uint32_t>> together;
  while (!open.empty()) {
    std::vector<std::uint64_t> s = open.back();
    open.pop_back();
    EXPECT_TRUE(mutexes.consistent(s.data()));
    for (std::uint32_t f = 0; f < gt.num_facts(); ++f) {
      for (std::uint32_t h = f + 1; h < gt.num_facts(); ++h) {
        if (GroundedTask::holds(s.data(), f) && GroundedTask::holds(s.data(), h)) together.insert({f, h});
      }
    }
    for (std::uint32_t o = 0; o < gt.operators().size(); ++o) {
      if (!gt.applicable(o, s.data())) continue;
      gt.apply(o, s.data(), next.data());
      if (seen.insert(next).second) open.push_back(next);
    }
  }
  EXPECT_GT(seen.size(), 20u);
  for (const auto& [f, h] : together) EXPECT_FALSE(mutexes.mutex(f, h)) << f << ", " << h;
  auto id = [&](const std::string& text) {
    for (std::uint32_t f = 0; f < gt.num_facts(); ++f) {
      if (atomese::write_compact(*task->kb, gt.fact(f)) == text) return static_cast<int>(f);
    }
    return -1;
  };
  const int held_a = id("(EvaluationLink (PredicateNode \"in-hand\") (ConceptNode \"A\"))");
  const int held_b = id("(EvaluationLink (PredicateNode \"in-hand\") (ConceptNode \"B\"))");
  const int free = id("(EvaluationLink (PredicateNode \"hand-free\") (ConceptNode \"robot\"))");
  const int a_on_b = id("(EvaluationLink (PredicateNode \"on\") (ListLink (ConceptNode \"A\") (ConceptNode \"B\")))");
  const int a_on_c = id("(EvaluationLink (PredicateNode \"on\") (ListLink (ConceptNode \"A\") (ConceptNode \"C\")))");
  ASSERT_TRUE(held_a >= 0 && held_b >= 0 && free >= 0 && a_on_b >= 0 && a_on_c >= 0);
  auto u = [](int f) { return static_cast<std::uint32_t>(f); };
  EXPECT_TRUE(mutexes.mutex(u(held_a), u(free)));
  EXPECT_TRUE(mutexes.mutex(u(free), u(held_a)));
  EXPECT_TRUE(mutexes.mutex(u(held_a), u(held_b)));
  EXPECT_TRUE(mutexes.mutex(u(a_on_b), u(a_on_c)));
  EXPECT_GT(mutexes.count(), 10u);
  // Too large a task for the budget: none computed, every set consistent.
  const FactMutexes none = FactMutexes::compute(gt, init.data(), /*max_work=*/10);
  EXPECT_FALSE(none.computed());
  EXPECT_TRUE(none.consistent(init.data()));
}

TEST(Perimeter, DistancesAreTheTrueDistancesUpToItsDepth) {
  // States along random walks of the three-blocks and paper tasks, and of a
  // task whose actions and goal forbid facts (the partial states hold facts
  // that must not hold): the perimeter's distance is the length of a
  // shortest plan from the state (by A* with the blind heuristic from it)
  // when that is at most its depth, and -1 otherwise; the operators it gives
  // reach the goal in that many steps.
  const std::vector<std::pair<std::string, const char*>> tasks = {
      {domain(), "tests/data/three-blocks.scm"},
      {domain(), "examples/paper-assembly/problem.scm"},
      {src("tests/data/lights-domain.scm"), "tests/data/lights-dark-kitchen.scm"}};
  for (const auto& [domain_file, problem] : tasks) {
    auto task = load({domain_file, src(problem)});
    ASSERT_TRUE(task);
    auto g = GroundedTask::ground(*task);
    ASSERT_TRUE(g.ok());
    GroundedTask& gt = *g.value();
    const std::vector<std::uint64_t> init = gt.pack(task->initial);
    for (unsigned depth : {1u, 2u, 3u, 4u, 5u}) {
     for (bool pruned : {false, true}) {
      // With the mutexes, fewer partial states, and the same distances from
      // the states a walk reaches.
      GoalPerimeter perimeter = GoalPerimeter::build(gt, depth, 4096,
                                                     pruned ? FactMutexes::compute(gt, init.data()) : FactMutexes{});
      if (!pruned && depth > 3) continue;  // thousands of partial states
      ASSERT_EQ(perimeter.depth(), depth) << problem;
      std::vector<std::uint64_t> state = gt.pack(task->initial), next(gt.words());
      std::mt19937_64 rng(depth);
      std::vector<std::uint32_t> ops;
      int within = 0, beyond = 0, dead = 0, start_distance = 0;
      for (int step = 0; step < 40; ++step) {
        auto blind = make_heuristic("blind", gt);
        ASSERT_TRUE(blind.ok());
        BestFirstSearch astar(*task, std::make_unique<GroundedSpace>(*task, gt, nullptr, state), {},
                              BestFirstSearch::Kind::kAStar, std::move(blind.value()));
        const SearchStatus status = astar.run();
        std::uint32_t member = 0;
        const int d = perimeter.distance(state.data(), member);
        if (status == SearchStatus::kUnsolvable) {  // the kitchen lit: walk again from the start
          ASSERT_EQ(d, -1) << problem << ", depth " << depth << ", step " << step;
          ++dead;
          state = gt.pack(task->initial);
          continue;
        }
        ASSERT_EQ(status, SearchStatus::kSolved) << problem;
        const int truth = static_cast<int>(astar.plan().size());
        if (step == 0) start_distance = truth;
        if (truth <= static_cast<int>(depth)) {
          ASSERT_EQ(d, truth) << problem << ", depth " << depth << ", step " << step;
          std::vector<std::uint64_t> s = state;
          const std::vector<std::uint32_t> to_goal = perimeter.path_to_goal(member);
          ASSERT_EQ(static_cast<int>(to_goal.size()), d);
          for (std::uint32_t o : to_goal) {
            ASSERT_TRUE(gt.applicable(o, s.data()));
            gt.apply(o, s.data(), next.data());
            s = next;
          }
          EXPECT_TRUE(gt.is_goal(s.data()));
          ++within;
        } else {
          ASSERT_EQ(d, -1) << problem << ", depth " << depth << ", step " << step;
          ++beyond;
        }
        // Walk on, mostly along a shortest plan, so that near states come up.
        gt.applicable_operators(state.data(), ops);
        ASSERT_FALSE(ops.empty());
        std::uint32_t o = ops[rng() % ops.size()];
        if (step % 4 != 0 && !astar.plan().empty()) {
          const Transition& first = astar.plan().front();
          for (std::uint32_t c : ops) {
            if (gt.operators()[c].action == first.action && gt.operators()[c].values == first.values) o = c;
          }
        }
        gt.apply(o, state.data(), next.data());
        state = next;
      }
      EXPECT_GT(within, 0) << problem << ", depth " << depth;
      if (start_distance > static_cast<int>(depth)) {
        EXPECT_GT(beyond, 0) << problem << ", depth " << depth;
      }
      if (std::string(problem).find("lights") != std::string::npos) {
        EXPECT_GT(dead, 0) << depth;
      }
     }
    }
  }
}

TEST(Perimeter, BreadthFirstSearchFindsShortestPlansWithFewerExpansions) {
  // The same lengths as plain breadth-first search, valid plans, fewer
  // expansions; a cap on the partial states makes the perimeter shallower.
  for (const char* problem : {"examples/paper-assembly/problem.scm", "tests/data/three-blocks.scm",
                              "tests/data/layer-order.scm"}) {
    auto task = load({domain(), src(problem)});
    ASSERT_TRUE(task);
    auto g = GroundedTask::ground(*task);
    ASSERT_TRUE(g.ok());
    ObjectSymmetries sym = ObjectSymmetries::find(*task, *g.value());
    GroundedBreadthFirstSearch plain(*task, *g.value(), {}, &sym, 0);
    ASSERT_EQ(plain.run(), SearchStatus::kSolved) << problem;
    for (int depth : {1, 2, 3, 8, GroundedBreadthFirstSearch::kAutoPerimeter}) {
      GroundedBreadthFirstSearch bfs(*task, *g.value(), {}, &sym, depth);
      ASSERT_EQ(bfs.run(), SearchStatus::kSolved) << problem;
      EXPECT_EQ(bfs.plan().size(), plain.plan().size()) << problem << ", depth " << depth;
      if (depth == GroundedBreadthFirstSearch::kAutoPerimeter) {
        EXPECT_LE(bfs.statistics().expanded, plain.statistics().expanded) << problem;
        continue;
      }
      // Grown at the start until the start state meets it, at most `depth`.
      EXPECT_EQ(bfs.statistics().perimeter,
                static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(depth), plain.plan().size())))
          << problem;
      if (plain.plan().size() > static_cast<std::size_t>(depth)) {
        EXPECT_LT(bfs.statistics().expanded, plain.statistics().expanded) << problem << ", depth " << depth;
      }
      std::vector<PlanStep> steps;
      for (const Transition& t : bfs.plan()) {
        const Action& a = task->actions[static_cast<std::size_t>(t.action)];
        steps.push_back(PlanStep{a.name, task->step_args(a, t.values), 0});
      }
      EXPECT_TRUE(validate_plan(*task, steps).valid) << problem << ", depth " << depth;
    }
  }
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  GoalPerimeter small = GoalPerimeter::build(*g.value(), 3, /*max_members=*/200);
  EXPECT_EQ(small.depth(), 2u);  // the third level has some 2,400 partial states
  EXPECT_LE(small.size(), 201u);
  EXPECT_FALSE(small.can_deepen());
  // Without the partial states that ask for mutex facts (two objects in the
  // hand, one on two things, ...), the same levels are far smaller.
  const std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  GoalPerimeter pruned = GoalPerimeter::build(*g.value(), 3, 200, FactMutexes::compute(*g.value(), init.data()));
  EXPECT_EQ(pruned.depth(), 3u);
  EXPECT_LT(pruned.size(), 50u);
  EXPECT_TRUE(pruned.can_deepen());
}

TEST(Perimeter, GoalsWithVariablesAndUnsolvableTasks) {
  // No perimeter for a goal with variables (the goal test alone); an
  // unsolvable task is still proven so.
  auto task = load({domain(), src("tests/data/variable-goal.scm")});
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  EXPECT_TRUE(GoalPerimeter::build(*g.value(), 2).empty());
  GroundedBreadthFirstSearch bfs(*task, *g.value(), {}, nullptr, 2);
  EXPECT_EQ(bfs.run(), SearchStatus::kSolved);
  EXPECT_EQ(bfs.statistics().perimeter, 0);
  auto cycle = load({domain(), src("tests/data/impossible-cycle.scm")});
  ASSERT_TRUE(cycle);
  auto gc = GroundedTask::ground(*cycle);
  ASSERT_TRUE(gc.ok());
  for (int depth : {2, 8, GroundedBreadthFirstSearch::kAutoPerimeter}) {
    GroundedBreadthFirstSearch none(*cycle, *gc.value(), {}, nullptr, depth);
    EXPECT_EQ(none.run(), SearchStatus::kUnsolvable) << depth;
  }
}

TEST(Symmetry, SameOptimalLengthWithFewerStates) {
  for (const char* p : {"examples/paper-assembly/problem.scm", "tests/data/three-blocks.scm"}) {
    auto task = load({domain(), src(p)});
    ASSERT_TRUE(task);
    Outcome plain = solve(*task, "grounded");
    Outcome reduced = solve(*task, "grounded+symmetry");
    ASSERT_EQ(reduced.status, SearchStatus::kSolved) << p;
    EXPECT_EQ(reduced.plan.size(), plain.plan.size()) << p;
    EXPECT_LE(reduced.stats.states, plain.stats.states) << p;
    EXPECT_EQ(ManipulationReplay(*task).replay(reduced.plan), "") << p;
  }
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  EXPECT_LT(solve(*task, "grounded+symmetry").stats.states * 5, solve(*task, "grounded").stats.states);
}

TEST(PackedStates, EachStateOnceWithStableIdsAcrossGrowth) {
  // Three words a state, 20,000 distinct states (the table grows several
  // times), each inserted twice, alternately one by one and in batches.
  PackedStates states(3, nullptr);
  std::mt19937_64 rng(11);
  std::vector<std::array<std::uint64_t, 3>> seen;
  std::set<std::array<std::uint64_t, 3>> distinct;
  while (distinct.size() < 20000) {
    std::array<std::uint64_t, 3> s{rng() & 0xff, rng() & 0xffff, rng() & 0x3};  // collisions in parts
    if (distinct.insert(s).second) seen.push_back(s);
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    std::copy(seen[i].begin(), seen[i].end(), states.scratch());
    auto [id, fresh] = states.insert(static_cast<std::uint32_t>(i / 2), static_cast<std::uint32_t>(i));
    ASSERT_TRUE(fresh) << i;
    ASSERT_EQ(id, i);
  }
  for (std::size_t i = 0; i < seen.size(); i += 4) {
    const std::size_t n = std::min<std::size_t>(4, seen.size() - i);
    states.begin_batch(n);
    for (std::size_t k = 0; k < n; ++k) {
      std::copy(seen[i + k].begin(), seen[i + k].end(), states.batch(k));
      states.stage(k, 0, 0);
    }
    for (std::size_t k = 0; k < n; ++k) states.fetch_staged(k);
    for (std::size_t k = 0; k < n; ++k) {
      auto [id, fresh] = states.insert_staged(k, 0, 0);
      ASSERT_FALSE(fresh) << i + k;
      ASSERT_EQ(id, i + k);
    }
  }
  ASSERT_EQ(states.size(), seen.size());
  for (std::size_t i = 0; i < seen.size(); i += 997) {
    EXPECT_TRUE(std::equal(seen[i].begin(), seen[i].end(), states.bits(static_cast<std::uint32_t>(i))));
    EXPECT_EQ(states.parent(static_cast<std::uint32_t>(i)), i / 2);  // a duplicate never overwrites
    EXPECT_EQ(states.op(static_cast<std::uint32_t>(i)), i);
  }
}

TEST(Task, FactsAreSplitIntoStaticAndFluent) {
  auto task = load({domain(), src("examples/paper-assembly/problem.scm")});
  ASSERT_TRUE(task);
  // 8 on/clear facts + hand-free are fluents; Inheritance and declarations are static.
  EXPECT_EQ(task->initial.size(), 9u);
  for (Handle f : task->initial) EXPECT_EQ(task->kb->type(f), types::kEvaluationLink);
  for (const Action& a : task->actions) EXPECT_EQ(a.parameters.size(), 2u) << a.name;
}

TEST(Task, BadDomainsAreReported) {
  auto none = load_task({src("tests/data/two-blocks.scm")});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no actions"), std::string::npos);
}

}  // namespace
}  // namespace atomplan::planner
