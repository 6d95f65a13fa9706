// The heuristics that read only the goal's facts: blind (0 at the goal,
// elsewhere the least a step costs; admissible) and goal count (the goal facts not yet as the goal
// wants them; not admissible, since an action may settle several). Both run
// on a grounded task's states and, without a grounding, on the lifted
// engine's (GoalFacts).
#pragma once

#include <memory>

#include "planner/heuristics/heuristic.h"

namespace atomplan::planner {

std::unique_ptr<Heuristic> make_blind(const GoalFacts& goal, int least_step = 1);
std::unique_ptr<Heuristic> make_goal_count(const GoalFacts& goal);

}  // namespace atomplan::planner
