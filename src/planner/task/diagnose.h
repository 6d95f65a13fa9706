// What can be told of a task without searching: why it cannot be solved.
#pragma once

#include <vector>

#include "atomplan/planner.h"
#include "planner/task/task.h"

namespace atomplan::planner {

// Explains why the task cannot be solved without searching, if it can tell:
// contradictory facts, goal atoms naming unknown objects, goal facts that no
// action adds and the initial state lacks. Empty when nothing is found.
std::vector<Reason> diagnose(const Task& task);

}  // namespace atomplan::planner
