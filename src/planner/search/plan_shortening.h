// Shorter plans from a satisficing search, without searching again: the
// loops of a plan (a state visited twice) are cut out, then each action is
// tried for removal together with the later actions that its removal makes
// inapplicable ("greedy action elimination", Nakhost & Müller 2010); a
// removal is kept when the rest still reaches the goal. The result is a
// valid plan, never longer or costlier than the input. Linear in the plan for the loops,
// quadratic for the elimination, in cheap bit operations.
//
// polish_plan then looks for a cheapest plan within a small budget.
#pragma once

#include <optional>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/successors.h"
#include "planner/task/task.h"

namespace atomplan::planner {

// The grounded operator of each step of `plan`; nullopt if a step is none of them.
std::optional<std::vector<std::uint32_t>> operator_ids(const GroundedTask& grounded, const std::vector<Transition>& plan);

// `plan` must be valid from the task's initial state; returns it unchanged
// if a step is not one of the grounded operators.
std::vector<Transition> shorten_plan(GroundedTask& grounded, const Task& task, const std::vector<Transition>& plan);

// A brief search for a cheapest plan (a shortest one where steps have no
// costs): A* with LM-cut, bounded by the cost of `plan`, for at most `seconds` (or `max_expansions`, or until `stop`). Cheap on small
// tasks, where a satisficing plan is most often a few steps too long.
struct Polished {
  std::vector<Transition> plan;  // a cheapest plan, or `plan` itself
  bool optimal = false;          // proven: the search ended within its budget
  long long expanded = 0;
};
Polished polish_plan(GroundedTask& grounded, const Task& task, const std::vector<Transition>& plan, double seconds,
                     const ObjectSymmetries* symmetries = nullptr, long long max_expansions = -1,
                     const StopFlag* stop = nullptr);

}  // namespace atomplan::planner
