// The registry of heuristics: one entry a heuristic, each defined beside its
// heuristic (name, documentation, named properties, factories); --help, the
// checks of a search (search/registry.h), construction and the public
// list_heuristics() all come from it, and no property is decided by a name.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "atomplan/planner.h"
#include "atomplan/result.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/heuristic.h"

namespace atomplan::planner {

struct HeuristicEntry {
  HeuristicInfo info;  // name, description, properties (atomplan/planner.h)
  // Made for a grounded task, counting its operators' costs under a cost type.
  std::function<std::unique_ptr<Heuristic>(const GroundedTask&, CostType)> make;
  // Made from the goal's facts alone (and the least a step can cost), for a
  // lifted search without a grounded task; null for a heuristic that needs
  // the grounded task (HeuristicProperties::needs_grounding).
  std::function<std::unique_ptr<Heuristic>(const GoalFacts&, int)> make_on_goal = nullptr;
};

// The entries, each defined in its heuristic's file.
HeuristicEntry blind_heuristic();      // blind.cc
HeuristicEntry goalcount_heuristic();  // blind.cc
HeuristicEntry hmax_heuristic();       // relaxed.cc
HeuristicEntry hadd_heuristic();       // relaxed.cc
HeuristicEntry hff_heuristic();        // relaxed.cc
HeuristicEntry lmcut_heuristic();      // lmcut.cc
HeuristicEntry lmcount_heuristic();    // landmark_count.cc

// Every entry, in the order --help lists them.
const std::vector<HeuristicEntry>& heuristic_registry();
const HeuristicEntry* find_heuristic(const std::string& name);

// Makes the named heuristic; an error for an unknown name, or a task it
// does not take (a goal with variables, conditional effects), that says
// what to use instead.
Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GroundedTask& task,
                                                  CostType type = CostType::kNormal);
// The same from the goal's facts alone (`ground_goal`: the goal has no
// variables; `least_step`: the least a step costs); an error for a
// heuristic that needs the grounded task.
Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GoalFacts& goal, bool ground_goal,
                                                  int least_step = 1);
// The least a step costs under `type`: over a grounded task's operators, or
// over a task's declared costs (0 where one is a variable).
int least_step_cost(const GroundedTask& task, CostType type);
int least_step_cost(const Task& task, CostType type);

}  // namespace atomplan::planner
