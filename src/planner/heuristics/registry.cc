#include "planner/heuristics/registry.h"

#include <algorithm>
#include <cmath>

namespace atomplan::planner {

const std::vector<HeuristicEntry>& heuristic_registry() {
  static const std::vector<HeuristicEntry> r = {blind_heuristic(), goalcount_heuristic(), hmax_heuristic(),
                                                lmcut_heuristic(), hadd_heuristic(),      hff_heuristic(),
                                                lmcount_heuristic()};
  return r;
}

std::vector<HeuristicInfo> list_heuristics() {
  std::vector<HeuristicInfo> out;
  for (const HeuristicEntry& e : heuristic_registry()) out.push_back(e.info);
  return out;
}

int least_step_cost(const GroundedTask& task, CostType type) {
  if (task.operators().empty()) return 1;
  int least = Heuristic::kInfinity;
  for (std::uint32_t o = 0; o < task.operators().size(); ++o) least = std::min(least, task.cost(o, type));
  return least;
}

int least_step_cost(const Task& task, CostType type) {
  if (type == CostType::kOne) return 1;
  int least = task.has_costs ? Task::kMaxSearchCost : 1;
  for (const Action& a : task.actions) {
    if (!task.has_costs) break;
    least = std::min(least, a.cost_variable >= 0 ? 0 : static_cast<int>(std::round(a.cost * task.cost_scale)));
  }
  return type == CostType::kPlusOne ? least + task.cost_scale : least;
}

GoalFacts goal_facts(const GroundedTask& task) { return {task.goal_facts(), task.goal_negative_facts()}; }

const HeuristicEntry* find_heuristic(const std::string& name) {
  for (const HeuristicEntry& h : heuristic_registry()) {
    if (h.info.name == name) return &h;
  }
  return nullptr;
}

namespace {
// The heuristics that take what `name` does not, for its error message.
std::string others_taking(bool (*takes)(const HeuristicProperties&)) {
  std::string some;
  for (const HeuristicEntry& e : heuristic_registry()) {
    if (takes(e.info.properties)) some += (some.empty() ? "" : " or ") + e.info.name + "()";
  }
  return some;
}
}  // namespace

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GroundedTask& task, CostType type) {
  const HeuristicEntry* entry = find_heuristic(name);
  if (entry == nullptr) return Error{"unknown heuristic '" + name + "'"};
  const HeuristicProperties& p = entry->info.properties;
  if (p.needs_ground_goal && !task.goal_is_ground()) {
    return Error{"heuristic " + name + " needs a goal without variables or alternatives (facts that must and must "
                 "not hold): use " +
                 others_taking([](const HeuristicProperties& q) { return !q.needs_ground_goal; })};
  }
  if (!p.conditional_effects && task.has_conditional_effects()) {
    // A step whose effects are several relaxed operators would be counted
    // once for each: not admissible (Fast Downward's LM-cut refuses them too).
    return Error{name + "() does not take conditional effects: use astar(hmax()) for a cheapest plan"};
  }
  return entry->make(task, type);
}

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GoalFacts& goal, bool ground_goal,
                                                  int least_step) {
  const HeuristicEntry* entry = find_heuristic(name);
  if (entry == nullptr) return Error{"unknown heuristic '" + name + "'"};
  if (entry->info.properties.needs_ground_goal && !ground_goal) {
    return Error{"heuristic " + name + " needs a goal without variables"};
  }
  if (!entry->make_on_goal) {
    return Error{name + "() needs the grounded task, and there is none (the domain cannot be grounded): use " +
                 others_taking([](const HeuristicProperties& q) { return !q.needs_grounding; })};
  }
  return entry->make_on_goal(goal, least_step);
}

}  // namespace atomplan::planner
