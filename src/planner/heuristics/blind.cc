#include "planner/heuristics/blind.h"

namespace atomplan::planner {
namespace {

bool holds(const std::uint64_t* s, std::uint32_t f) { return (s[f / 64] >> (f % 64)) & 1U; }

// The goal facts not yet as the goal wants them.
int unsettled(const GoalFacts& g, const std::uint64_t* s) {
  int n = 0;
  for (std::uint32_t f : g.pos) n += holds(s, f) ? 0 : 1;
  for (std::uint32_t f : g.neg) n += holds(s, f) ? 1 : 0;
  return n;
}

class Blind : public Heuristic {
 public:
  Blind(GoalFacts g, int step) : g_(std::move(g)), step_(step) {}
  int compute(const std::uint64_t* s) override { return unsettled(g_, s) == 0 ? 0 : step_; }
  bool admissible() const override { return true; }

 private:
  GoalFacts g_;
  int step_;
};

class GoalCount : public Heuristic {
 public:
  explicit GoalCount(GoalFacts g) : g_(std::move(g)) {}
  int compute(const std::uint64_t* s) override { return unsettled(g_, s); }
  bool admissible() const override { return false; }

 private:
  GoalFacts g_;
};

}  // namespace

std::unique_ptr<Heuristic> make_blind(const GoalFacts& goal, int least_step) {
  return std::make_unique<Blind>(goal, least_step);
}
std::unique_ptr<Heuristic> make_goal_count(const GoalFacts& goal) { return std::make_unique<GoalCount>(goal); }

}  // namespace atomplan::planner
