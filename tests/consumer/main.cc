// Plans the paper's task through the installed library's one entry point.
//   consumer DOMAIN.scm PROBLEM.scm   -> prints the plan, one step a line
#include <iostream>

#include "planner/planner.h"
#include "planner/task.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer DOMAIN PROBLEM\n";
    return 2;
  }
  auto task = atomplan::planner::load_task({argv[1], argv[2]});
  if (!task) {
    std::cerr << task.error().to_string() << "\n";
    return 2;
  }
  atomplan::planner::PlanRequest request;
  request.alias = "optimal";
  atomplan::planner::PlanResult r = atomplan::planner::plan(*task.value(), request);
  if (!r.solved()) {
    std::cerr << "no plan: " << atomplan::planner::to_string(r.status) << "\n";
    return 3;
  }
  for (const atomplan::planner::Transition& t : r.plan) {
    const auto& a = task.value()->actions[static_cast<std::size_t>(t.action)];
    std::cout << task.value()->step_text(a, t.values) << "\n";
  }
  return 0;
}
