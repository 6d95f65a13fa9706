// A plan's causal links and the explanations built on them (why_step), on
// domains that are not the paper's: gripper, IPC-2000 blocks and logistics.
#include "planner/task/causal_links.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "pddl_helpers.h"
#include "planner/task/successors.h"
#include "planner/task/validate.h"
#include "search_helpers.h"

namespace atomplan::planner {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The states a plan passes through, the initial one first.
std::vector<State> states_of(const Task& task, const std::vector<Transition>& plan) {
  LiftedSuccessorGenerator gen(task);
  std::vector<State> states{task.initial};
  for (const Transition& t : plan) states.push_back(gen.apply(states.back(), t));
  return states;
}

bool holds(const State& s, Handle h) { return std::binary_search(s.begin(), s.end(), h); }

// What a causal link promises: the producer makes the fact true (false, for
// one that must be absent), and so it stays until the consumer.
void expect_links_are_causal(const Task& task, const std::vector<Transition>& plan) {
  const std::vector<State> states = states_of(task, plan);
  const std::vector<CausalLink> links = causal_links(task, plan);
  ASSERT_FALSE(links.empty());
  for (const CausalLink& l : links) {
    ASSERT_LT(l.producer, l.consumer);
    ASSERT_LE(l.consumer, plan.size());
    EXPECT_EQ(holds(states[l.producer], l.fact), l.absent) << fact_text(task, l.fact);
    for (std::size_t k = l.producer + 1; k <= l.consumer; ++k) {
      EXPECT_NE(holds(states[k], l.fact), l.absent) << fact_text(task, l.fact) << " after step " << k;
    }
  }
}

std::vector<Transition> transitions(Task& task, const std::string& text) {
  auto steps = parse_plan(task, text, "plan");
  EXPECT_TRUE(steps.ok()) << (steps.ok() ? "" : steps.error().to_string());
  std::vector<Transition> out;
  if (!steps) return out;
  const ValidationReport report = validate_plan(task, steps.value(), &out);
  EXPECT_TRUE(report.valid) << report.message;
  return out;
}

// tests/data/pddl's rooms: negative preconditions and a negative goal.
std::shared_ptr<Task> rooms() {
  return testing::benchmark_task("../pddl/rooms-domain.pddl", "../pddl/rooms-problem.pddl");
}

const char* const kOneBall =
    "(define (problem one) (:domain gripper) (:objects rooma roomb ball1 left right)"
    " (:init (room rooma) (room roomb) (ball ball1) (gripper left) (gripper right) (at-robby rooma)"
    "  (at ball1 rooma) (free left) (free right))"
    " (:goal (at ball1 roomb)))";

TEST(CausalLinks, AStepIsExplainedByTheChainToTheGoal) {
  auto task = test::load_pddl(test::kGripper, kOneBall);
  ASSERT_TRUE(task);
  const auto plan = transitions(*task, "(pick ball1 rooma left)\n(move rooma roomb)\n(drop ball1 roomb left)\n");
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(step_words(*task, plan[0]), "(pick ball1 rooma left)");
  EXPECT_EQ(why_step(*task, plan, 0),
            "It makes (carry ball1 left) true, which step 3, (drop ball1 roomb left), needs; "
            "step 3 makes (at ball1 roomb) true, which the goal needs.");
  EXPECT_EQ(why_step(*task, plan, 1),
            "It makes (at-robby roomb) true, which step 3, (drop ball1 roomb left), needs; "
            "step 3 makes (at ball1 roomb) true, which the goal needs.");
  EXPECT_EQ(why_step(*task, plan, 2), "It makes (at ball1 roomb) true, which the goal needs.");
  EXPECT_EQ(why_step(*task, plan, 3), "There is no such step in the plan.");
  expect_links_are_causal(*task, plan);
}

TEST(CausalLinks, AStepNothingNeedsIsSaidToBeUseless) {
  auto task = test::load_pddl(test::kGripper, kOneBall);
  ASSERT_TRUE(task);
  // The last move serves nothing: the goal is already reached.
  const auto plan =
      transitions(*task, "(pick ball1 rooma left)\n(move rooma roomb)\n(drop ball1 roomb left)\n(move roomb rooma)\n");
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(why_step(*task, plan, 3), "Nothing the goal or a later step needs comes from it.");
}

TEST(CausalLinks, AFactIsLinkedToTheLastStepThatMadeItTrue) {
  auto task = test::load_pddl(test::kGripper, kOneBall);
  ASSERT_TRUE(task);
  // (at-robby roomb) is made by step 2, undone by 3 and made again by 4:
  // the drop at step 5 needs step 4's, not step 2's.
  const auto plan = transitions(*task,
                                "(pick ball1 rooma left)\n(move rooma roomb)\n(move roomb rooma)\n"
                                "(move rooma roomb)\n(drop ball1 roomb left)\n");
  ASSERT_EQ(plan.size(), 5u);
  expect_links_are_causal(*task, plan);
  EXPECT_EQ(why_step(*task, plan, 1),
            "It makes (at-robby roomb) true, which step 3, (move roomb rooma), needs; "
            "step 3 makes (at-robby rooma) true, which step 4, (move rooma roomb), needs; "
            "step 4 makes (at-robby roomb) true, which step 5, (drop ball1 roomb left), needs; "
            "step 5 makes (at ball1 roomb) true, which the goal needs.");
}

// Every step of a shortest plan serves the goal (a step that served none
// could go), and the links keep their promise, in domains of different
// shapes: two hands, a tower, negative preconditions and goals.
void every_step_serves_the_goal(const std::shared_ptr<Task>& task) {
  ASSERT_TRUE(task);
  const PlanResult r = test::plan_with(*task, "bfs");
  ASSERT_TRUE(r.solved()) << r.search;
  expect_links_are_causal(*task, r.plan);
  for (std::size_t i = 0; i < r.plan.size(); ++i) {
    EXPECT_TRUE(ends_with(why_step(*task, r.plan, i), "which the goal needs.")) << "step " << i + 1;
  }
}

TEST(CausalLinks, EveryStepOfAFoundPlanServesTheGoal) {
  every_step_serves_the_goal(test::load_pddl(
      test::kGripper,
      "(define (problem two) (:domain gripper) (:objects rooma roomb ball1 ball2 ball3 left right)"
      " (:init (room rooma) (room roomb) (ball ball1) (ball ball2) (ball ball3) (gripper left) (gripper right)"
      "  (at-robby rooma) (at ball1 rooma) (at ball2 rooma) (at ball3 rooma) (free left) (free right))"
      " (:goal (and (at ball1 roomb) (at ball2 roomb) (at ball3 roomb))))"));
  every_step_serves_the_goal(testing::blocks("probBLOCKS-6-0.pddl"));
  every_step_serves_the_goal(rooms());
}

TEST(CausalLinks, AStepThatMakesAFactFalseServesWhatNeedsItAbsent) {
  auto task = rooms();
  ASSERT_TRUE(task);
  const auto plan = transitions(*task,
                                "(switch-on r2d2 home)\n(walk r2d2 home hall)\n(walk r2d2 hall lab)\n"
                                "(switch-on r2d2 lab)\n(walk r2d2 lab hall)\n");
  ASSERT_EQ(plan.size(), 5u);
  // The goal wants the robot out of the lab: the last walk makes that so.
  EXPECT_EQ(why_step(*task, plan, 4), "It makes (at r2d2 lab) false, which the goal needs.");
  EXPECT_EQ(why_step(*task, plan, 3), "It makes (lit lab) true, which the goal needs.");
}

TEST(CausalLinks, BlocksStepsNameTheirFacts) {
  auto task = testing::blocks("probBLOCKS-4-0.pddl");
  ASSERT_TRUE(task);
  const PlanResult r = test::plan_with(*task, "bfs");
  ASSERT_TRUE(r.solved()) << r.search;
  // The last step achieves a goal fact, said as PDDL writes it.
  const std::string last = why_step(*task, r.plan, r.plan.size() - 1);
  EXPECT_EQ(last.rfind("It makes (on ", 0), 0u) << last;
  EXPECT_TRUE(ends_with(last, " true, which the goal needs.")) << last;
}

}  // namespace
}  // namespace atomplan::planner
