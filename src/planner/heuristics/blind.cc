#include "planner/heuristics/blind.h"
#include "planner/heuristics/registry.h"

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

HeuristicEntry blind_heuristic() {
  return {{.name = "blind",
           .description = "0 at the goal, elsewhere the least a step costs",
           .properties = {.admissible = true}},
          [](const GroundedTask& t, CostType c) { return make_blind(goal_facts(t), least_step_cost(t, c)); },
          [](const GoalFacts& g, int least) { return make_blind(g, least); }};
}

HeuristicEntry goalcount_heuristic() {
  return {{.name = "goalcount",
           .description = "the goal facts not yet as the goal wants them (needs no grounding: runs on the lifted "
                          "engine too)",
           .properties = {.needs_ground_goal = true}},
          [](const GroundedTask& t, CostType) { return make_goal_count(goal_facts(t)); },
          [](const GoalFacts& g, int) { return make_goal_count(g); }};
}

}  // namespace atomplan::planner
