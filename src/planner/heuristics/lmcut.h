// LM-cut (Helmert & Domshlak): a sum of disjunctive action landmarks from h_max cuts (admissible).
#pragma once

#include <memory>

#include "planner/heuristics.h"

namespace atomplan::planner {

// LM-cut for `task`; in A* a state starts from its parent's landmarks.
std::unique_ptr<Heuristic> make_lmcut(const GroundedTask& task);

}  // namespace atomplan::planner
