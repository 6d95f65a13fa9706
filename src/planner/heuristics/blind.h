// The blind heuristic: 0 at the goal, 1 elsewhere (admissible).
#pragma once

#include <memory>

#include "planner/heuristics.h"

namespace atomplan::planner {

// The blind heuristic for `task`.
std::unique_ptr<Heuristic> make_blind(const GroundedTask& task);

}  // namespace atomplan::planner
