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
       [](const GroundedTask& t) { return Ptr(make_blind(t)); }},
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

}  // namespace atomplan::planner
