#include "planner/grounding/cost_type.h"

namespace atomplan::planner {

std::string to_string(CostType t) {
  switch (t) {
    case CostType::kOne: return "one";
    case CostType::kPlusOne: return "plusone";
    case CostType::kNormal: break;
  }
  return "normal";
}

std::optional<CostType> parse_cost_type(std::string_view text) {
  for (CostType t : {CostType::kNormal, CostType::kOne, CostType::kPlusOne}) {
    if (text == to_string(t)) return t;
  }
  return std::nullopt;
}

}  // namespace atomplan::planner
