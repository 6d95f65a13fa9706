// Plan neighbourhood graph search (cheaper plans around a plan), and the
// grounded space's paths under symmetries that it relies on.
#include <gtest/gtest.h>

#include <string>

#include "pddl_helpers.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/registry.h"
#include "planner/search/best_first.h"
#include "planner/search/plan_neighbourhood.h"
#include "planner/search/state_space.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/validate.h"

namespace atomplan::planner {
namespace {

using test::kGripper;

std::string gripper_problem(int balls) {
  std::string objects, init, goal;
  for (int b = 1; b <= balls; ++b) {
    const std::string ball = "ball" + std::to_string(b);
    objects += " " + ball;
    init += " (ball " + ball + ") (at " + ball + " rooma)";
    goal += " (at " + ball + " roomb)";
  }
  return "(define (problem p) (:domain gripper) (:objects rooma roomb left right" + objects +
         ") (:init (room rooma) (room roomb) (gripper left) (gripper right) (free left) (free right) (at-robby rooma)" +
         init + ") (:goal (and" + goal + ")))";
}

// One ball a trip, in the left hand: 4 steps a ball, less the last trip back.
std::string one_ball_a_trip(int balls) {
  std::string plan;
  for (int b = 1; b <= balls; ++b) {
    const std::string ball = "ball" + std::to_string(b);
    plan += "(pick " + ball + " rooma left)\n(move rooma roomb)\n(drop " + ball + " roomb left)\n";
    if (b < balls) plan += "(move roomb rooma)\n";
  }
  return plan;
}

std::vector<Transition> transitions_of(Task& task, const std::string& text) {
  auto steps = parse_plan(task, text, "plan");
  EXPECT_TRUE(steps.ok()) << (steps.ok() ? "" : steps.error().to_string());
  std::vector<Transition> plan;
  if (!steps) return plan;
  const ValidationReport report = validate_plan(task, steps.value(), &plan);
  EXPECT_TRUE(report.valid) << report.message;
  return plan;
}

// The grounded operator written as "(pick ball1 rooma left)".
std::uint32_t operator_named(const Task& task, const GroundedTask& g, const std::string& written) {
  for (std::uint32_t o = 0; o < g.operators().size(); ++o) {
    std::string text = "(" + task.actions[static_cast<std::size_t>(g.operators()[o].action)].name;
    for (Handle v : g.operators()[o].values) text += " " + std::string(task.kb->name(v));
    if (text + ")" == written) return o;
  }
  ADD_FAILURE() << "no operator " << written;
  return 0;
}

// A grounded gripper task of `balls` balls, its hands interchangeable
// (symmetries found) or not.
struct Grounded {
  std::shared_ptr<Task> task;
  std::unique_ptr<GroundedTask> grounded;
  ObjectSymmetries symmetries;
};
Grounded ground(const std::string& domain, const std::string& problem, bool symmetric) {
  Grounded out;
  out.task = test::load_pddl(domain, problem);
  if (!out.task) return out;
  auto g = GroundedTask::ground(*out.task);
  EXPECT_TRUE(g.ok());
  if (!g.ok()) return Grounded{};
  out.grounded = std::move(g.value());
  if (symmetric) {
    out.symmetries = ObjectSymmetries::find(*out.task, *out.grounded);
    EXPECT_FALSE(out.symmetries.empty());
  }
  return out;
}

TEST(PlanNeighbourhood, GripperComesToCarryTwoBallsATrip) {
  // Six balls one a trip: 23 steps; both hands: 3 trips of 5 steps and 2
  // walks back, 17 (the whole space is small: the last round explores all
  // of it, so the plan is a shortest one). With the hands interchangeable
  // the graph merges symmetric states and the plan must still replay.
  for (const bool symmetric : {false, true}) {
    Grounded t = ground(kGripper, gripper_problem(6), symmetric);
    ASSERT_TRUE(t.grounded);
    Task* task = t.task.get();
    GroundedTask& g = *t.grounded;
    const ObjectSymmetries& symmetries = t.symmetries;
    const std::vector<Transition> slow = transitions_of(*task, one_ball_a_trip(6));
    ASSERT_EQ(slow.size(), 23U);
    PlanNeighbourhoodSearch search(*task, g, {}, slow, symmetric ? &symmetries : nullptr);
    ASSERT_EQ(search.run(), SearchStatus::kSolved);
    EXPECT_GE(search.improvements(), 1);
    EXPECT_EQ(search.plan().size(), 17U) << "symmetric " << symmetric;
    const ValidationReport replay = validate_transitions(*task, search.plan());
    EXPECT_TRUE(replay.valid) << replay.message;
  }
}

TEST(PlanNeighbourhood, ARoundExploresNoMoreThanItsStates) {
  // Ten balls one a trip: 39 steps, the space ~10^5 states. With rounds of
  // at most 2,000 states (a state's successors past the limit aside) the
  // graph holds the plan's near neighbours only: shorter trips where they
  // are found, a plan that still replays; the whole space gives 29.
  Grounded t = ground(kGripper, gripper_problem(10), false);
  ASSERT_TRUE(t.grounded);
  Task* task = t.task.get();
  GroundedTask& g = *t.grounded;
  const std::vector<Transition> slow = transitions_of(*task, one_ball_a_trip(10));
  ASSERT_EQ(slow.size(), 39U);
  PlanNeighbourhoodSearch near(*task, g, {}, slow, nullptr, 2000);
  ASSERT_EQ(near.run(), SearchStatus::kSolved);
  EXPECT_GE(near.improvements(), 1);
  EXPECT_LT(near.plan().size(), 39U);
  EXPECT_LE(near.statistics().states, 2000 + 40);
  EXPECT_TRUE(validate_transitions(*task, near.plan()).valid);
  PlanNeighbourhoodSearch whole(*task, g, {}, slow);
  ASSERT_EQ(whole.run(), SearchStatus::kSolved);
  EXPECT_EQ(whole.plan().size(), 29U);
  // Stopped by its time limit long before that: solved still, with the best
  // plan so far (the given one at worst), which replays.
  SearchLimits brief;
  brief.seconds = 0.005;
  PlanNeighbourhoodSearch stopped(*task, g, brief, slow);
  ASSERT_EQ(stopped.run(), SearchStatus::kSolved);
  EXPECT_LE(stopped.plan().size(), 39U);
  EXPECT_LT(stopped.statistics().states, whole.statistics().states);
  EXPECT_TRUE(validate_transitions(*task, stopped.plan()).valid);
}

TEST(PlanNeighbourhood, ACheapestPlanIsKeptAndCostsCount) {
  // Roads: flying a-c costs 100; driving a-b-c, two steps, 7: found.
  Grounded t = ground(test::kRoadsDomain, test::roads_problem(true), false);
  ASSERT_TRUE(t.grounded);
  Task* task = t.task.get();
  GroundedTask& g = *t.grounded;
  PlanNeighbourhoodSearch fly(*task, g, {}, transitions_of(*task, "(fly a c)\n"));
  ASSERT_EQ(fly.run(), SearchStatus::kSolved);
  EXPECT_EQ(fly.improvements(), 1);
  EXPECT_EQ(task->search_cost(fly.plan()), task->search_cost(transitions_of(*task, "(drive a b)\n(drive b c)\n")));
  EXPECT_EQ(fly.plan().size(), 2U);
  // Given the cheapest plan, it keeps it.
  const std::vector<Transition> drive = transitions_of(*task, "(drive a b)\n(drive b c)\n");
  PlanNeighbourhoodSearch kept(*task, g, {}, drive);
  ASSERT_EQ(kept.run(), SearchStatus::kSolved);
  EXPECT_EQ(kept.improvements(), 0);
  EXPECT_EQ(kept.plan(), drive);
}

TEST(GroundedSpace, APathThroughASymmetricStateStillReplays) {
  // The state after (pick ball1 rooma left) is stored; (pick ball1 rooma
  // right) reaches the same state up to the hands. Making that the first
  // step of the path to the state after (drop ball1 roomb left) needs the
  // drop to be by the right hand: path() replaces it.
  Grounded t = ground(kGripper, gripper_problem(1), true);
  ASSERT_TRUE(t.grounded);
  Task* task = t.task.get();
  GroundedTask& g = *t.grounded;
  const ObjectSymmetries& symmetries = t.symmetries;
  GroundedSpace space(*task, g, &symmetries);
  space.start();
  std::uint32_t at = 0;
  for (const char* step : {"(pick ball1 rooma left)", "(move rooma roomb)", "(drop ball1 roomb left)"}) {
    const std::uint32_t o = operator_named(*task, g, step);
    space.generate(at, o);
    at = space.insert_pending(at, o).first;
  }
  ASSERT_EQ(space.size(), 4U);
  const std::uint32_t right = operator_named(*task, g, "(pick ball1 rooma right)");
  space.generate(0, right);
  const auto [held, fresh] = space.insert_pending(0, right);
  ASSERT_FALSE(fresh);  // merged with the left hand's
  ASSERT_EQ(held, 1U);
  space.set_parent(held, 0, right);
  const std::vector<Transition> plan = space.path(at);
  ASSERT_EQ(plan.size(), 3U);
  const ValidationReport replay = validate_transitions(*task, plan);
  EXPECT_TRUE(replay.valid) << replay.message;
  const Operator& last = g.operators()[operator_named(*task, g, "(drop ball1 roomb right)")];
  EXPECT_EQ(plan.back().action, last.action);
  EXPECT_EQ(plan.back().values, last.values);
}

TEST(GroundedSpace, WeightedAStarReopensSymmetricStatesIntoPlansThatReplay) {
  // Weighted A* with h_FF on gripper, bounded as the anytime search bounds
  // it, reaches states again by cheaper paths through the other hand's
  // states (merged by symmetry) and reopens them: its plans are the paths of
  // such re-parented states (each of these four did not replay before, nor
  // did the anytime alias's plan on IPC's prob20: exit 70).
  Grounded t = ground(kGripper, gripper_problem(10), true);
  ASSERT_TRUE(t.grounded);
  Task* task = t.task.get();
  GroundedTask& g = *t.grounded;
  const ObjectSymmetries& symmetries = t.symmetries;
  for (const int weight : {5, 3, 2, 1}) {
    BestFirstSearch search(*task, g, {}, BestFirstSearch::Kind::kAStar,
                           std::move(make_heuristic("hff", g, CostType::kPlusOne).value()), &symmetries);
    search.set_weight(weight);
    search.set_bound(30);  // as the anytime search bounds it: only plans shorter than 30 (the shortest is 29)
    ASSERT_EQ(search.run(), SearchStatus::kSolved) << weight;
    const ValidationReport replay = validate_transitions(*task, search.plan());
    EXPECT_TRUE(replay.valid) << "weight " << weight << ": " << replay.message;
  }
}

}  // namespace
}  // namespace atomplan::planner
