// Plan validation: replays a plan through the matcher ("with parameters"
// mode) and says whether it reaches the goal, or which precondition of which
// step fails.
#pragma once

#include <string>
#include <vector>

#include "planner/task/successors.h"
#include "planner/task/task.h"
#include "atomplan/result.h"

namespace atomplan::planner {

struct PlanStep {
  std::string action;
  std::vector<Handle> args;
  int line = 0;
};

struct ValidationReport {
  bool valid = false;
  std::string message;  // what failed, or "the plan reaches the goal in N steps"
};

// Parses a plan in the paper's format, a step a line:
//   (unstack (ConceptNode "SnapRing1") (ConceptNode "SnapRing2"))
Result<std::vector<PlanStep>> parse_plan(Task& task, const std::string& text, const std::string& file);

// When valid and `transitions` is given, it receives the plan as the
// planner's transitions (every variable of each step bound). Safe beside
// plan() calls on the same Task in other threads: the replay takes the
// knowledge base's call lock (planner.h).
ValidationReport validate_plan(const Task& task, const std::vector<PlanStep>& plan,
                               std::vector<Transition>* transitions = nullptr);

// The same for a plan a search found: every plan is replayed so before it is
// printed or executed, whichever engine and search found it (a failed replay
// is an internal error, never a success).
ValidationReport validate_transitions(const Task& task, const std::vector<Transition>& plan);

}  // namespace atomplan::planner
