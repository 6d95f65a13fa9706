// Conditional and universal effects (PDDL's when and forall in effects):
// read from PDDL into nested BindLinks, applied by the lifted engine (the
// matcher on the state before the step) and by the grounded one (ground
// conditional effects on bits), which must agree; the heuristics that take
// them, LM-cut's refusal, export-pddl's round trip, and IPC's
// miconic-simpleadl (read from ../shared where present).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "pddl/export.h"
#include "pddl/pddl.h"
#include "planner/grounding/grounded_task.h"
#include "atomplan/planner.h"
#include "planner/search/registry.h"
#include "planner/task/successors.h"
#include "planner/task/diagnose.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"
#include "pddl_helpers.h"

namespace atomplan::planner {
namespace {

using test::load_pddl;
using test::plan_with;
std::shared_ptr<Task> load(const std::string& d, const std::string& p) { return load_pddl(d, p); }

// Every lamp that is on goes off and every lamp that is off goes on, in one
// step: each condition reads the state before it (read one after the other,
// the second would turn the first's lamps on again).
const char* kLamps =
    "(define (domain lamps) (:requirements :typing :conditional-effects :negative-preconditions) (:types lamp)"
    " (:predicates (on ?x - lamp) (power))"
    " (:action flip :parameters () :precondition (power)"
    "  :effect (forall (?x - lamp) (and (when (on ?x) (not (on ?x))) (when (not (on ?x)) (on ?x))))))";
const char* kLampsProblem =
    "(define (problem p) (:domain lamps) (:objects l1 l2 l3 - lamp) (:init (power) (on l1))"
    " (:goal (and (not (on l1)) (on l2) (on l3))))";

TEST(ConditionalEffects, EveryConditionReadsTheStateBeforeTheStep) {
  auto task = load(kLamps, kLampsProblem);
  ASSERT_TRUE(task);
  EXPECT_TRUE(task->has_conditional_effects);
  ASSERT_EQ(task->actions.size(), 1u);
  EXPECT_EQ(task->actions[0].conditional.size(), 2u);
  LiftedSuccessorGenerator gen(*task);
  State after = gen.apply(task->initial, Transition{0, {}});
  EXPECT_EQ(after.size(), 2u);  // on l2, on l3 (power is static)
  EXPECT_TRUE(gen.is_goal(after));
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_TRUE(g.value()->has_conditional_effects());
  ASSERT_EQ(g.value()->operators().size(), 1u);
  EXPECT_EQ(g.value()->operators()[0].cond.size(), 6u);  // two an lamp
  std::vector<std::uint64_t> bits = g.value()->pack(task->initial), next(bits.size());
  g.value()->apply(0, bits.data(), next.data());
  EXPECT_EQ(g.value()->unpack(next.data()), after);
  for (Engine e : {Engine::kGrounded, Engine::kLifted}) {
    for (const char* search : {"bfs", "astar(hmax())", "gbfs(hff(), lmcount())", "ehc(hff())", "astar(blind())"}) {
      PlanResult r = plan_with(*task, search, e);
      ASSERT_TRUE(r.solved()) << search << " " << to_string(e);
      EXPECT_EQ(r.plan.size(), 1u) << search << " " << to_string(e);
    }
  }
}

// A lift: stop serves whoever is aboard for this floor and boards whoever
// waits here (miconic-simpleadl's stop, with a delete and an add in one
// effect).
const char* kLift =
    "(define (domain lift) (:requirements :adl :typing) (:types passenger floor)"
    " (:predicates (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor) (above ?a ?b - floor)"
    "  (boarded ?p - passenger) (served ?p - passenger) (lift-at ?f - floor))"
    " (:action stop :parameters (?f - floor) :precondition (lift-at ?f)"
    "  :effect (and (forall (?p - passenger) (when (and (boarded ?p) (destin ?p ?f)) (and (not (boarded ?p)) (served ?p))))"
    "               (forall (?p - passenger) (when (and (origin ?p ?f) (not (served ?p))) (boarded ?p)))))"
    " (:action up :parameters (?a ?b - floor) :precondition (and (lift-at ?a) (above ?a ?b))"
    "  :effect (and (lift-at ?b) (not (lift-at ?a))))"
    " (:action down :parameters (?a ?b - floor) :precondition (and (lift-at ?a) (above ?b ?a))"
    "  :effect (and (lift-at ?b) (not (lift-at ?a)))))";
const char* kLiftProblem =
    "(define (problem l) (:domain lift) (:objects p1 p2 p3 - passenger f0 f1 f2 f3 - floor)"
    " (:init (above f0 f1) (above f0 f2) (above f0 f3) (above f1 f2) (above f1 f3) (above f2 f3) (lift-at f0)"
    "  (origin p1 f1) (destin p1 f3) (origin p2 f3) (destin p2 f0) (origin p3 f2) (destin p3 f1))"
    " (:goal (and (served p1) (served p2) (served p3))))";

TEST(ConditionalEffects, BothEnginesFindTheSameShortestPlans) {
  auto task = load(kLift, kLiftProblem);
  ASSERT_TRUE(task);
  PlanResult lifted = plan_with(*task, "bfs", Engine::kLifted);
  PlanResult grounded = plan_with(*task, "bfs", Engine::kGrounded);
  ASSERT_TRUE(lifted.solved());
  ASSERT_TRUE(grounded.solved());
  EXPECT_EQ(lifted.plan.size(), grounded.plan.size());
  EXPECT_EQ(plan_with(*task, "astar(hmax())").plan.size(), lifted.plan.size());
  for (const char* search : {"ehc(hff())", "gbfs(hff(), lmcount())", "gbfs(hadd())", "anytime(hff())"}) {
    PlanResult r = plan_with(*task, search);
    ASSERT_TRUE(r.solved()) << search;
    EXPECT_TRUE(validate_transitions(*task, r.plan).valid) << search;
    EXPECT_GE(r.plan.size(), lifted.plan.size()) << search;
  }
}

TEST(ConditionalEffects, LmCutIsRefusedAndTheOptimalAliasTakesHmax) {
  auto task = load(kLift, kLiftProblem);
  ASSERT_TRUE(task);
  PlanResult refused = plan_with(*task, "astar(lmcut())");
  EXPECT_EQ(refused.status, PlanStatus::kUnsupported);
  ASSERT_FALSE(refused.reasons.empty());
  EXPECT_NE(refused.reasons[0].message.find("astar(hmax())"), std::string::npos) << refused.reasons[0].message;
  PlanRequest r;
  r.alias = "optimal";
  std::vector<std::string> notes;
  r.on_note = [&](const std::string& n) { notes.push_back(n); };
  PlanResult res = plan(*task, r);
  ASSERT_TRUE(res.solved());
  EXPECT_EQ(res.search, "astar(hmax())");
  EXPECT_EQ(res.plan.size(), plan_with(*task, "bfs", Engine::kLifted).plan.size());
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) { return n.find("conditional effects") != std::string::npos && n.find("astar(hmax())") != std::string::npos; }));
}

TEST(ConditionalEffects, ExportPddlWritesThemBack) {
  auto task = load(kLift, kLiftProblem);
  ASSERT_TRUE(task);
  auto out = pddl::export_task(*task, "lift", "l");
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_NE(out->domain.find(":conditional-effects"), std::string::npos) << out->domain;
  EXPECT_NE(out->domain.find("(forall (?"), std::string::npos) << out->domain;
  EXPECT_NE(out->domain.find("(when (and"), std::string::npos) << out->domain;
  auto again = load(out->domain, out->problem);
  ASSERT_TRUE(again);
  EXPECT_EQ(plan_with(*again, "bfs").plan.size(), plan_with(*task, "bfs").plan.size());
}

TEST(ConditionalEffects, AnEffectInsideAnotherOrACostInsideOneIsRefused) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  std::string d = kLamps;
  d.replace(d.find("(not (on ?x))) (when"), 20, "(not (on ?x))) (increase (total-cost) 1) (when");
  auto r = pddl::translate_text(*kb, d, kLampsProblem, "lamps.pddl", "p.pddl");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("inside forall or when"), std::string::npos) << r.error().to_string();
}

// Quantified, disjunctive and implied conditions: a box is sealed once every
// red item is in it; an item goes in if it is red or the box holds
// something already; the goal asks for a sealed box holding a plain item.
const char* kBoxes =
    "(define (domain boxes) (:requirements :adl :typing) (:types item box)"
    " (:predicates (in ?i - item ?b - box) (sealed ?b - box) (loose ?i - item) (red ?i - item))"
    " (:action seal :parameters (?b - box)"
    "  :precondition (and (not (sealed ?b)) (forall (?i - item) (imply (red ?i) (in ?i ?b))))"
    "  :effect (sealed ?b))"
    " (:action put :parameters (?i - item ?b - box)"
    "  :precondition (and (loose ?i) (not (sealed ?b)) (or (red ?i) (exists (?j - item) (in ?j ?b))))"
    "  :effect (and (in ?i ?b) (not (loose ?i)))))";
const char* kBoxesProblem =
    "(define (problem b) (:domain boxes) (:objects r1 r2 w1 w2 - item b1 b2 - box)"
    " (:init (red r1) (red r2) (loose r1) (loose r2) (loose w1) (loose w2))"
    " (:goal (and (sealed b1) (exists (?i - item) (and (in ?i b1) (not (red ?i)))))))";

TEST(Formulas, QuantifiedAndDisjunctiveConditionsOnBothEngines) {
  auto task = load(kBoxes, kBoxesProblem);
  ASSERT_TRUE(task);
  // put r1, put r2 (red: allowed), put w1 (the box holds something), seal.
  PlanResult lifted = plan_with(*task, "bfs", Engine::kLifted);
  PlanResult grounded = plan_with(*task, "bfs", Engine::kGrounded);
  ASSERT_TRUE(lifted.solved());
  ASSERT_TRUE(grounded.solved());
  EXPECT_EQ(lifted.plan.size(), 4u);
  EXPECT_EQ(grounded.plan.size(), 4u);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_FALSE(g.value()->goal_is_ground());  // two alternatives (w1 or w2): the matcher tests the goal
  for (const char* search : {"bfs", "astar(blind())"}) {
    PlanResult r = plan_with(*task, search);
    ASSERT_TRUE(r.solved()) << search;
    EXPECT_TRUE(validate_transitions(*task, r.plan).valid) << search;
  }
  PlanResult refused = plan_with(*task, "astar(hmax())");
  EXPECT_EQ(refused.status, PlanStatus::kUnsupported);
  ASSERT_FALSE(refused.reasons.empty());
  EXPECT_NE(refused.reasons[0].message.find("blind()"), std::string::npos) << refused.reasons[0].message;
  // A plain item first is refused: the box holds nothing and w1 is not red.
  auto kb_plan = parse_plan(*task, "(put w1 b1)\n", "plan");
  ASSERT_TRUE(kb_plan.ok());
  ValidationReport v = validate_plan(*task, kb_plan.value());
  EXPECT_FALSE(v.valid);
  // Sealing before the red items are in is refused too.
  auto early = parse_plan(*task, "(seal b1)\n", "plan");
  ASSERT_TRUE(early.ok());
  EXPECT_FALSE(validate_plan(*task, early.value()).valid);
  // Written back as PDDL and read again: the same shortest plan.
  auto out = pddl::export_task(*task, "boxes", "b");
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_NE(out->domain.find(":disjunctive-preconditions"), std::string::npos);
  auto again = load(out->domain, out->problem);
  ASSERT_TRUE(again);
  EXPECT_EQ(plan_with(*again, "bfs").plan.size(), 4u);
}

TEST(Formulas, AGoalFormulaThatFoldsToFactsKeepsTheHeuristics) {
  // forall over the red items: the static red facts fold it into two goal facts.
  std::string problem = kBoxesProblem;
  problem.replace(problem.find("(:goal"), std::string::npos,
                  "(:goal (forall (?i - item) (imply (red ?i) (in ?i b2)))))");
  auto task = load(kBoxes, problem);
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  EXPECT_TRUE(g.value()->goal_is_ground());
  EXPECT_EQ(g.value()->goal_facts().size(), 2u);
  PlanResult r = plan_with(*task, "gbfs(hff(), lmcount())");
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.plan.size(), 2u);
}

// IPC's assembly (quantified and disjunctive preconditions, conditional
// effects whose conditions quantify), where ../shared is.
TEST(Formulas, AssemblyIsSolved) {
  const std::filesystem::path dir = std::filesystem::path(ATOMPLAN_SHARED_DIR) / "benchmarks" / "ipc" / "assembly";
  if (!std::filesystem::exists(dir / "domain.pddl")) GTEST_SKIP() << dir << " is absent";
  auto read = [](const std::filesystem::path& p) {
    std::ifstream s(p);
    return std::string(std::istreambuf_iterator<char>(s), {});
  };
  for (const char* name : {"prob01.pddl", "prob02.pddl"}) {
    auto task = load(read(dir / "domain.pddl"), read(dir / name));
    ASSERT_TRUE(task) << name;
    PlanRequest r;
    r.alias = "fast";
    r.seconds = 20;
    PlanResult res = plan(*task, r);
    ASSERT_TRUE(res.solved()) << name;
    EXPECT_TRUE(validate_transitions(*task, res.plan).valid) << name;
    PlanResult lifted = plan_with(*task, "gbfs(hff())", Engine::kLifted);
    ASSERT_TRUE(lifted.solved()) << name;
  }
}

// Random tasks with conditional effects (seeded): the two engines decide
// each alike, with plans of one length; the heuristic searches' plans are
// valid and never shorter.
std::pair<std::string, std::string> random_task(std::mt19937& rng) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  auto atom = [&](const std::vector<std::string>& args) {
    auto arg = [&] { return args[static_cast<std::size_t>(pick(static_cast<int>(args.size())))]; };
    const int p = pick(4);
    return p < 2 ? "(p" + std::to_string(p) + " " + arg() + ")" : "(q" + std::to_string(p - 2) + " " + arg() + " " + arg() + ")";
  };
  auto literal = [&](const std::vector<std::string>& args) { return pick(4) == 0 ? "(not " + atom(args) + ")" : atom(args); };
  std::string d = "(define (domain r) (:requirements :adl)"
                  " (:predicates (p0 ?a) (p1 ?a) (q0 ?a ?b) (q1 ?a ?b))";
  for (int a = 0, n = 2 + pick(3); a < n; ++a) {
    std::vector<std::string> params;
    for (int v = 0, k = 1 + pick(2); v < k; ++v) params.push_back("?v" + std::to_string(v));
    d += " (:action a" + std::to_string(a) + " :parameters (";
    for (const std::string& v : params) d += " " + v;
    d += ") :precondition (and";
    for (int k = 0, m = 1 + pick(2); k < m; ++k) d += " " + literal(params);
    std::vector<std::string> with_w = params;
    with_w.push_back("?w");
    switch (pick(6)) {  // a formula, read by the matcher on one engine and folded into preconditions on the other
      case 0: d += " (or " + literal(params) + " " + literal(params) + ")"; break;
      case 1: d += " (forall (?w) (imply " + atom(with_w) + " " + literal(with_w) + "))"; break;
      case 2: d += " (not (exists (?w) (and " + atom(with_w) + " " + literal(with_w) + ")))"; break;
      case 3: d += " (exists (?w) " + literal(with_w) + ")"; break;
      default: break;
    }
    d += ") :effect (and";
    for (int k = 0, m = pick(2); k < m; ++k) d += " " + literal(params);
    for (int k = 0, m = 1 + pick(2); k < m; ++k) {
      std::vector<std::string> scope = params;
      const bool forall = pick(2) == 0;
      if (forall) scope.push_back("?w");
      std::string when = "(when (and " + literal(scope) + (pick(2) ? " " + literal(scope) : "") + ") (and " +
                         literal(scope) + (pick(2) ? " " + literal(scope) : "") + "))";
      d += forall ? " (forall (?w) " + when + ")" : " " + when;
    }
    d += "))";
  }
  d += ")";
  const int objects = 2 + pick(2);
  std::vector<std::string> objs;
  for (int o = 0; o < objects; ++o) objs.push_back("o" + std::to_string(o));
  std::string p = "(define (problem r1) (:domain r) (:objects";
  for (const std::string& o : objs) p += " " + o;
  p += ") (:init";
  for (int k = 0, n = 1 + pick(4); k < n; ++k) p += " " + atom(objs);
  p += ") (:goal (and";
  for (int k = 0, n = 1 + pick(3); k < n; ++k) p += " " + atom(objs);
  p += ")))";
  return {d, p};
}

TEST(ConditionalEffects, TheEnginesAgreeOnRandomTasks) {
  std::mt19937 rng(1221);
  int solvable = 0, decided = 0;
  for (int i = 0; i < 600; ++i) {
    auto [d, p] = random_task(rng);
    auto task = load(d, p);
    ASSERT_TRUE(task) << d << "\n" << p;
    if (!diagnose(*task).empty()) continue;
    PlanResult lifted = plan_with(*task, "bfs", Engine::kLifted);
    PlanResult grounded = plan_with(*task, "bfs", Engine::kGrounded);
    if (lifted.status != PlanStatus::kSolved && lifted.status != PlanStatus::kUnsolvable) continue;
    ++decided;
    ASSERT_EQ(lifted.status, grounded.status) << d << "\n" << p;
    if (!lifted.solved()) continue;
    ++solvable;
    EXPECT_EQ(lifted.plan.size(), grounded.plan.size()) << d << "\n" << p;
    EXPECT_EQ(plan_with(*task, "astar(hmax())").plan.size(), lifted.plan.size()) << d << "\n" << p;
    for (const char* search : {"gbfs(hff(), lmcount())", "ehc(hff())"}) {
      PlanResult r = plan_with(*task, search);
      ASSERT_TRUE(r.solved()) << search << "\n" << d << "\n" << p;
      EXPECT_GE(r.plan.size(), lifted.plan.size());
    }
  }
  EXPECT_GT(decided, 350);
  EXPECT_GT(solvable, 70) << decided << " decided";  // (the tasks differ by compiler: argument order)
}

// IPC's miconic-simpleadl, where ../shared is: the first instances solved
// by the fast alias, and one shortest length checked on both engines.
TEST(ConditionalEffects, MiconicSimpleAdlIsSolved) {
  const std::filesystem::path dir =
      std::filesystem::path(ATOMPLAN_SHARED_DIR) / "benchmarks" / "ipc" / "miconic-simpleadl";
  if (!std::filesystem::exists(dir / "domain.pddl")) GTEST_SKIP() << dir << " is absent";
  auto read = [](const std::filesystem::path& p) {
    std::ifstream s(p);
    return std::string(std::istreambuf_iterator<char>(s), {});
  };
  for (const char* name : {"s1-0.pddl", "s5-0.pddl", "s11-0.pddl"}) {
    auto task = load(read(dir / "domain.pddl"), read(dir / name));
    ASSERT_TRUE(task) << name;
    PlanRequest r;
    r.alias = "fast";
    r.seconds = 20;
    PlanResult res = plan(*task, r);
    ASSERT_TRUE(res.solved()) << name;
    EXPECT_TRUE(validate_transitions(*task, res.plan).valid) << name;
  }
  auto task = load(read(dir / "domain.pddl"), read(dir / "s5-0.pddl"));
  ASSERT_TRUE(task);
  EXPECT_EQ(plan_with(*task, "bfs", Engine::kLifted).plan.size(), 14u);
  EXPECT_EQ(plan_with(*task, "astar(hmax())", Engine::kGrounded).plan.size(), 14u);
}

}  // namespace
}  // namespace atomplan::planner
