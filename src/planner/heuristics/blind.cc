#include "planner/heuristics/blind.h"

#include <algorithm>

namespace atomplan::planner {
namespace {

class Blind : public Heuristic {
 public:
  explicit Blind(const GroundedTask& t) : t_(t) {}
  int compute(const std::uint64_t* s) override { return goal_holds(s) ? 0 : 1; }
  bool admissible() const override { return true; }

 private:
  bool goal_holds(const std::uint64_t* s) const {
    for (std::uint32_t f : t_.goal_facts()) {
      if (!((s[f / 64] >> (f % 64)) & 1U)) return false;
    }
    return true;
  }
  const GroundedTask& t_;
};

}  // namespace

std::unique_ptr<Heuristic> make_blind(const GroundedTask& task) { return std::make_unique<Blind>(task); }

}  // namespace atomplan::planner
