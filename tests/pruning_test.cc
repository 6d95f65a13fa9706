// The operators the grounding drops: those no reachable state can apply
// (h^2-mutex preconditions) and those that lead only to dead ends (they need
// or add a fact from which the goal cannot be reached).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "atomese/writer.h"
#include "pddl_helpers.h"
#include "planner/grounding/grounded_task.h"
#include "planner/grounding/mutexes.h"
#include "atomplan/planner.h"
#include "planner/task/task.h"

namespace atomplan::planner {
namespace {

// IPC-2011's parking as written: nothing keeps a car from moving behind
// itself, after which it is never clear again.
const char* const kParking =
    "(define (domain parking) (:requirements :strips :typing) (:types car curb)"
    " (:predicates (at-curb ?car - car) (at-curb-num ?car - car ?curb - curb) (behind-car ?car ?front-car - car)"
    "  (car-clear ?car - car) (curb-clear ?curb - curb))"
    " (:action move-curb-to-curb :parameters (?car - car ?curbsrc ?curbdest - curb)"
    "  :precondition (and (car-clear ?car) (curb-clear ?curbdest) (at-curb-num ?car ?curbsrc))"
    "  :effect (and (not (curb-clear ?curbdest)) (curb-clear ?curbsrc) (at-curb-num ?car ?curbdest)"
    "   (not (at-curb-num ?car ?curbsrc))))"
    " (:action move-curb-to-car :parameters (?car - car ?curbsrc - curb ?cardest - car)"
    "  :precondition (and (car-clear ?car) (car-clear ?cardest) (at-curb-num ?car ?curbsrc) (at-curb ?cardest))"
    "  :effect (and (not (car-clear ?cardest)) (curb-clear ?curbsrc) (behind-car ?car ?cardest)"
    "   (not (at-curb-num ?car ?curbsrc)) (not (at-curb ?car))))"
    " (:action move-car-to-curb :parameters (?car - car ?carsrc - car ?curbdest - curb)"
    "  :precondition (and (car-clear ?car) (curb-clear ?curbdest) (behind-car ?car ?carsrc))"
    "  :effect (and (not (curb-clear ?curbdest)) (car-clear ?carsrc) (at-curb-num ?car ?curbdest)"
    "   (not (behind-car ?car ?carsrc)) (at-curb ?car)))"
    " (:action move-car-to-car :parameters (?car - car ?carsrc - car ?cardest - car)"
    "  :precondition (and (car-clear ?car) (car-clear ?cardest) (behind-car ?car ?carsrc) (at-curb ?cardest))"
    "  :effect (and (not (car-clear ?cardest)) (car-clear ?carsrc) (behind-car ?car ?cardest)"
    "   (not (behind-car ?car ?carsrc)))))";

// Cars c1 .. c3 on curbs k1 .. k3 as `init` places them; `goal` as given.
std::string parking_problem(const std::string& init, const std::string& goal) {
  return "(define (problem p) (:domain parking) (:objects c1 c2 c3 - car k1 k2 k3 - curb) (:init " + init +
         ") (:goal (and " + goal + ")))";
}
const char* const kInit =
    "(at-curb c1) (at-curb-num c1 k1) (car-clear c1) (at-curb c2) (at-curb-num c2 k2) (behind-car c3 c2)"
    " (car-clear c3) (curb-clear k3)";

std::string fact_text(const Task& task, const GroundedTask& g, std::uint32_t f) {
  return atomese::write_compact(*task.kb, g.fact(f));
}

// Every state the operators reach from the start, and whether the goal is
// reachable from each (backwards over the state graph).
struct StateGraph {
  std::vector<std::vector<std::uint64_t>> states;
  std::vector<char> alive;
};
StateGraph explore(GroundedTask& g, const Task& task) {
  StateGraph sg;
  std::map<std::vector<std::uint64_t>, std::uint32_t> id;
  std::vector<std::vector<std::uint32_t>> parents;
  std::vector<std::uint64_t> next(g.words());
  auto add = [&](const std::vector<std::uint64_t>& s) {
    auto [it, fresh] = id.try_emplace(s, static_cast<std::uint32_t>(sg.states.size()));
    if (fresh) sg.states.push_back(s), parents.emplace_back();
    return it->second;
  };
  add(g.pack(task.initial));
  for (std::uint32_t i = 0; i < sg.states.size(); ++i) {
    for (std::uint32_t o = 0; o < g.operators().size(); ++o) {
      if (!g.applicable(o, sg.states[i].data())) continue;
      g.apply(o, sg.states[i].data(), next.data());
      parents[add(next)].push_back(i);
    }
  }
  sg.alive.assign(sg.states.size(), 0);
  std::vector<std::uint32_t> open;
  for (std::uint32_t i = 0; i < sg.states.size(); ++i) {
    if (g.is_goal(sg.states[i].data())) sg.alive[i] = 1, open.push_back(i);
  }
  while (!open.empty()) {
    const std::uint32_t i = open.back();
    open.pop_back();
    for (std::uint32_t p : parents[i]) {
      if (!sg.alive[p]) sg.alive[p] = 1, open.push_back(p);
    }
  }
  return sg;
}

// Goals, and the cars they move: a car among them moved behind itself is a
// dead end (it is never clear again), another car is not.
struct Case {
  std::string goal;
  std::vector<std::string> cars;
};
const std::vector<Case> kCases = {
    {"(at-curb-num c3 k1) (behind-car c1 c2)", {"c1", "c2", "c3"}},
    {"(behind-car c2 c3)", {"c2", "c3"}},
    {"(at-curb-num c1 k3) (at-curb-num c2 k1) (at-curb-num c3 k2)", {"c1", "c2", "c3"}},
    {"(behind-car c2 c1) (at-curb-num c3 k2)", {"c1", "c2", "c3"}}};

std::string behind_itself(const std::string& car) {
  return "(EvaluationLink (PredicateNode \"behind-car\") (ListLink (ConceptNode \"" + car + "\") (ConceptNode \"" +
         car + "\")))";
}

TEST(DeadEnds, NoStateOnTheWayToTheGoalHoldsADeadFact) {
  // Without the pruning, every state the operators reach (dead ends
  // included): a fact dead_ends() reports is in no state from which the
  // goal is reachable; a car behind itself is reported.
  for (const auto& [goal, cars] : kCases) {
    auto task = test::load_pddl(kParking, parking_problem(kInit, goal));
    ASSERT_TRUE(task);
    auto g = GroundedTask::ground(*task, GroundedTask::kDefaultMaxOperators, nullptr,
                                  std::numeric_limits<std::size_t>::max(), /*prune=*/false);
    ASSERT_TRUE(g.ok()) << g.error().message;
    GroundedTask& gt = *g.value();
    EXPECT_EQ(gt.pruned_operators() + gt.dead_end_operators(), 0U);
    const std::vector<std::uint64_t> init = gt.pack(task->initial);
    const FactMutexes m = FactMutexes::compute(gt, init.data());
    ASSERT_TRUE(m.computed());
    const std::vector<std::uint32_t> dead = m.dead_ends(gt, gt.goal_facts(), init.data(), 100'000'000);
    std::set<std::string> names;
    for (std::uint32_t f : dead) names.insert(fact_text(*task, gt, f));
    for (const char* car : {"c1", "c2", "c3"}) {
      const bool moved = std::find(cars.begin(), cars.end(), car) != cars.end();
      EXPECT_EQ(names.contains(behind_itself(car)), moved) << goal << ": " << car;
    }
    const StateGraph sg = explore(gt, *task);
    EXPECT_GT(sg.states.size(), 50U);
    std::size_t dead_states = 0;
    for (std::size_t i = 0; i < sg.states.size(); ++i) {
      const bool holds_dead = std::any_of(dead.begin(), dead.end(),
                                          [&](std::uint32_t f) { return GroundedTask::holds(sg.states[i].data(), f); });
      if (holds_dead) ++dead_states;
      EXPECT_FALSE(holds_dead && sg.alive[i]) << goal << ": a state on the way to the goal holds a reported fact";
    }
    EXPECT_GT(dead_states, 0U) << goal;  // the pruning has something to do
    // No budget: nothing decided, nothing reported.
    EXPECT_TRUE(m.dead_ends(gt, gt.goal_facts(), init.data(), 0).empty());
  }
}

TEST(DeadEnds, TheGroundingDropsTheirOperatorsAndKeepsEveryPlan) {
  for (const auto& [goal, cars] : kCases) {
    auto task = test::load_pddl(kParking, parking_problem(kInit, goal));
    ASSERT_TRUE(task);
    auto g = GroundedTask::ground(*task);
    ASSERT_TRUE(g.ok()) << g.error().message;
    const GroundedTask& gt = *g.value();
    // Moving a car behind itself from one of 3 curbs, for each car the goal
    // moves (from behind another car, or from behind itself, h^2 finds the
    // operators inapplicable: the car would be behind a car and at a curb,
    // or clear and behind itself).
    EXPECT_EQ(gt.dead_end_operators(), 3 * cars.size()) << goal;
    for (const Operator& op : gt.operators()) {
      const Action& a = task->actions[static_cast<std::size_t>(op.action)];
      const std::vector<Handle> args = task->step_args(a, op.values);
      const std::string car = atomese::write_compact(*task->kb, args[0]);
      const bool moved = std::any_of(cars.begin(), cars.end(),
                                     [&](const std::string& c) { return car == "(ConceptNode \"" + c + "\")"; });
      if (a.name == "move-curb-to-car" && moved) {
        EXPECT_NE(args[0], args[2]) << goal;
      }
      if (a.name == "move-car-to-curb") {
        EXPECT_NE(args[0], args[1]) << goal;
      }
      if (a.name == "move-car-to-car") {
        EXPECT_TRUE(args[0] != args[1] && args[0] != args[2]) << goal;
      }
    }
    // The shortest plans stay: the lifted engine (every operator) and the
    // grounded one agree, with breadth-first search and with A*.
    auto lifted = test::plan_with(*task, "bfs", Engine::kLifted, false);
    ASSERT_EQ(lifted.status, PlanStatus::kSolved) << goal;
    auto grounded = test::plan_with(*task, "bfs", Engine::kGrounded, false);
    ASSERT_EQ(grounded.status, PlanStatus::kSolved) << goal;
    EXPECT_EQ(lifted.plan.size(), grounded.plan.size()) << goal;
    auto astar = test::plan_with(*task, "astar(lmcut())", Engine::kGrounded, false);
    EXPECT_EQ(astar.plan.size(), lifted.plan.size()) << goal;
  }
  // A goal that wants a car behind itself: that fact is not dead, and the
  // plans are the same both ways.
  auto task = test::load_pddl(kParking, parking_problem(kInit, "(behind-car c1 c1) (at-curb-num c2 k1)"));
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(g.value()->dead_end_operators(), 3U);  // c2 behind itself; c1 is wanted so, c3 may be out of the way so
  auto lifted = test::plan_with(*task, "bfs", Engine::kLifted, false);
  auto grounded = test::plan_with(*task, "bfs", Engine::kGrounded, false);
  ASSERT_EQ(lifted.status, PlanStatus::kSolved);
  ASSERT_EQ(grounded.status, PlanStatus::kSolved);
  EXPECT_EQ(lifted.plan.size(), grounded.plan.size());
}

}  // namespace
}  // namespace atomplan::planner
