// Shorter plans from a satisficing search, without searching again: the
// loops of a plan (a state visited twice) are cut out, then each action is
// tried for removal together with the later actions that its removal makes
// inapplicable ("greedy action elimination", Nakhost & Müller 2010); a
// removal is kept when the rest still reaches the goal. The result is a
// valid plan, never longer than the input. Linear in the plan for the loops,
// quadratic for the elimination, in cheap bit operations.
#pragma once

#include <vector>

#include "planner/grounded.h"
#include "planner/successors.h"
#include "planner/task.h"

namespace atomplan::planner {

// `plan` must be valid from the task's initial state; returns it unchanged
// if a step is not one of the grounded operators.
std::vector<Transition> shorten_plan(GroundedTask& grounded, const Task& task, const std::vector<Transition>& plan);

}  // namespace atomplan::planner
