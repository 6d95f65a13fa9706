// What a search or a heuristic counts for a step (LAMA's cost types, Fast
// Downward's operator_cost.h): its cost, 1 (the plan's length), or its cost
// plus one unit (so that a step that costs nothing still counts).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace atomplan::planner {

enum class CostType { kNormal, kOne, kPlusOne };
std::string to_string(CostType t);
// kNormal for "normal", and so on; nullopt for another word.
std::optional<CostType> parse_cost_type(std::string_view text);

}  // namespace atomplan::planner
