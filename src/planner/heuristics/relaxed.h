// h_max, h_add and h_FF: the delete relaxation (h_max admissible; h_FF with preferred operators).
#pragma once

#include <memory>

#include "planner/heuristics/heuristic.h"

namespace atomplan::planner {

enum class RelaxedKind { kMax, kAdd, kFF };
// kMax: the costliest goal fact; kAdd: the sum of their costs; kFF: a
// relaxed plan's cost; each with the operators' costs under `type`.
std::unique_ptr<Heuristic> make_relaxed(const GroundedTask& task, RelaxedKind kind, CostType type = CostType::kNormal);

}  // namespace atomplan::planner
