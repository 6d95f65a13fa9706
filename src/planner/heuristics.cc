#include "planner/heuristics.h"

#include <algorithm>
#include <cmath>

#include "planner/heuristics/blind.h"
#include "planner/heuristics/lmcut.h"
#include "planner/heuristics/relaxed.h"
#include "planner/landmarks.h"

namespace atomplan::planner {

const std::vector<HeuristicInfo>& heuristic_registry() {
  using Ptr = std::unique_ptr<Heuristic>;
  using Costs = CostType;
  static const std::vector<HeuristicInfo> r = {
      {"blind", "0 at the goal, elsewhere the least a step costs", true, false, false,
       [](const GroundedTask& t, Costs c) { return Ptr(make_blind(goal_facts(t), least_step_cost(t, c))); },
       [](const GoalFacts& g, int least) { return Ptr(make_blind(g, least)); }},
      {"goalcount", "the goal facts not yet as the goal wants them (needs no grounding: runs on the lifted engine too)",
       false, false, true, [](const GroundedTask& t, Costs) { return Ptr(make_goal_count(goal_facts(t))); },
       [](const GoalFacts& g, int) { return Ptr(make_goal_count(g)); }},
      {"hmax", "the costliest goal fact under the delete relaxation (admissible)", true, false, true,
       [](const GroundedTask& t, Costs c) { return Ptr(make_relaxed(t, RelaxedKind::kMax, c)); }},
      {"lmcut",
       "LM-cut: a sum of disjunctive action landmarks from h_max cuts (admissible, much stronger than hmax); in A*, "
       "a state starts from its parent's landmarks",
       true, false, true, [](const GroundedTask& t, Costs c) { return Ptr(make_lmcut(t, c)); }},
      {"hadd", "the sum of the goal facts' relaxed costs", false, false, true,
       [](const GroundedTask& t, Costs c) { return Ptr(make_relaxed(t, RelaxedKind::kAdd, c)); }},
      {"hff", "the cost of a relaxed plan (FF's heuristic), with preferred operators", false, false, true,
       [](const GroundedTask& t, Costs c) { return Ptr(make_relaxed(t, RelaxedKind::kFF, c)); }},
      {"lmcount",
       "landmarks still to reach, each at its cheapest achiever's cost (LAMA's), with preferred operators; "
       "path-dependent: gbfs only",
       false, true, true, [](const GroundedTask& t, Costs c) { return Ptr(std::make_unique<LandmarkCount>(t, c)); }},
  };
  return r;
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

const HeuristicInfo* find_heuristic(const std::string& name) {
  for (const HeuristicInfo& h : heuristic_registry()) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GroundedTask& task, CostType type) {
  const HeuristicInfo* info = find_heuristic(name);
  if (info == nullptr) return Error{"unknown heuristic '" + name + "'"};
  if (info->needs_ground_goal && !task.goal_is_ground()) {
    return Error{"heuristic " + name + " needs a goal without variables or alternatives (facts that must and must "
                 "not hold): use blind()"};
  }
  if (name == "lmcut" && task.has_conditional_effects()) {
    // A step whose effects are several relaxed operators would be counted
    // once for each: not admissible (Fast Downward's LM-cut refuses them too).
    return Error{"lmcut() does not take conditional effects: use astar(hmax()) for a cheapest plan"};
  }
  return info->make(task, type);
}

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GoalFacts& goal, bool ground_goal,
                                                  int least_step) {
  const HeuristicInfo* info = find_heuristic(name);
  if (info == nullptr) return Error{"unknown heuristic '" + name + "'"};
  if (info->needs_ground_goal && !ground_goal) return Error{"heuristic " + name + " needs a goal without variables"};
  if (!info->make_on_goal) {
    std::string some;
    for (const HeuristicInfo& i : heuristic_registry()) {
      if (i.make_on_goal) some += (some.empty() ? "" : " or ") + i.name + "()";
    }
    return Error{name + "() needs the grounded task, and there is none (the domain cannot be grounded): use " + some};
  }
  return info->make_on_goal(goal, least_step);
}

}  // namespace atomplan::planner
