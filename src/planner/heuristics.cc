#include "planner/heuristics.h"

#include "planner/heuristics/blind.h"
#include "planner/heuristics/lmcut.h"
#include "planner/heuristics/relaxed.h"
#include "planner/landmarks.h"

namespace atomplan::planner {

const std::vector<HeuristicInfo>& heuristic_registry() {
  using Ptr = std::unique_ptr<Heuristic>;
  static const std::vector<HeuristicInfo> r = {
      {"blind", "0 at the goal, 1 elsewhere", true, false, false,
       [](const GroundedTask& t) { return Ptr(make_blind(goal_facts(t))); },
       [](const GoalFacts& g) { return Ptr(make_blind(g)); }},
      {"goalcount", "the goal facts not yet as the goal wants them (needs no grounding: runs on the lifted engine too)",
       false, false, true, [](const GroundedTask& t) { return Ptr(make_goal_count(goal_facts(t))); },
       [](const GoalFacts& g) { return Ptr(make_goal_count(g)); }},
      {"hmax", "the costliest goal fact under the delete relaxation (admissible)", true, false, true,
       [](const GroundedTask& t) { return Ptr(make_relaxed(t, RelaxedKind::kMax)); }},
      {"lmcut",
       "LM-cut: a sum of disjunctive action landmarks from h_max cuts (admissible, much stronger than hmax); in A*, "
       "a state starts from its parent's landmarks",
       true, false, true, [](const GroundedTask& t) { return Ptr(make_lmcut(t)); }},
      {"hadd", "the sum of the goal facts' relaxed costs", false, false, true,
       [](const GroundedTask& t) { return Ptr(make_relaxed(t, RelaxedKind::kAdd)); }},
      {"hff", "the length of a relaxed plan (FF's heuristic), with preferred operators", false, false, true,
       [](const GroundedTask& t) { return Ptr(make_relaxed(t, RelaxedKind::kFF)); }},
      {"lmcount", "landmarks still to reach (LAMA's), with preferred operators; path-dependent: gbfs only", false,
       true, true, [](const GroundedTask& t) { return Ptr(std::make_unique<LandmarkCount>(t)); }},
  };
  return r;
}

GoalFacts goal_facts(const GroundedTask& task) { return {task.goal_facts(), task.goal_negative_facts()}; }

const HeuristicInfo* find_heuristic(const std::string& name) {
  for (const HeuristicInfo& h : heuristic_registry()) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GroundedTask& task) {
  const HeuristicInfo* info = find_heuristic(name);
  if (info == nullptr) return Error{"unknown heuristic '" + name + "'"};
  if (info->needs_ground_goal && !task.goal_is_ground()) {
    return Error{"heuristic " + name + " needs a goal without variables"};
  }
  return info->make(task);
}

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GoalFacts& goal, bool ground_goal) {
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
  return info->make_on_goal(goal);
}

}  // namespace atomplan::planner
