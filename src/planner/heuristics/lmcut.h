// LM-cut (Helmert & Domshlak): a sum of disjunctive action landmarks from h_max cuts (admissible).
#pragma once

#include <memory>

#include "planner/heuristics/heuristic.h"

namespace atomplan::planner {

// LM-cut for `task`, with the operators' costs under `type`; in A* a state
// starts from its parent's landmarks.
std::unique_ptr<Heuristic> make_lmcut(const GroundedTask& task, CostType type = CostType::kNormal);

}  // namespace atomplan::planner
