// An ordered goal ("First put A on B, then put C on A."), planned step by
// step: each step's goal from where the step before ends, so that the steps
// are reached in the order the operator gave.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "atomplan/planner.h"
#include "atomplan/result.h"
#include "facts/fact.h"
#include "planner/task/task.h"

namespace atomplan::facts {

// The facts that hold after `plan`: those of `before` that no action
// changes, and the fluents of the state the plan ends in.
std::vector<Fact> facts_after(const planner::Task& task, const std::vector<Fact>& before,
                              const std::vector<planner::Transition>& plan);

struct StepPlan {
  std::vector<Fact> goal;
  std::shared_ptr<planner::Task> task;
  planner::PlanResult result;
};

// Plans `goals` in turn with `plan_one`, each from the facts the plan before
// leaves; stops after the first without a plan (its result says why). An
// error when a task cannot be made (the domain, a fact).
Result<std::vector<StepPlan>> plan_in_order(const std::string& domain, const std::vector<Fact>& facts,
                                            const std::vector<std::vector<Fact>>& goals,
                                            const std::function<planner::PlanResult(const planner::Task&)>& plan_one);

}  // namespace atomplan::facts
