// Plans with atomplan's library, as a program that embeds it does:
//   embed DOMAIN PROBLEM    the task read from files (Atomese .scm or PDDL .pddl)
//   embed --built-in        a task built in code: two cubes to swap, on the manipulation domain
// prints the plan, one step a line, and what it costs.
#include <atomplan/planner.h>

#include <iostream>
#include <memory>
#include <string>

namespace ap = atomplan::planner;

namespace {

// The manipulation domain's facts for two cubes stacked on the workbench,
// and the goal of swapping them, built atom by atom.
atomplan::Result<std::shared_ptr<ap::Task>> built_in(const std::string& domain) {
  ap::TaskBuilder b;
  b.domain_file(domain);
  for (const char* cube : {"Cube1", "Cube2"}) b.fact(ap::TaskBuilder::is_a(cube, "object"));
  b.fact(ap::TaskBuilder::is_a("workbench", "fixed-object"));
  b.fact(ap::TaskBuilder::is_a("robot", "robot"));
  b.fact(ap::TaskBuilder::predicate("on", {"Cube1", "Cube2"}));
  b.fact(ap::TaskBuilder::predicate("on", {"Cube2", "workbench"}));
  b.fact(ap::TaskBuilder::predicate("clear", {"Cube1"}));
  b.fact(ap::TaskBuilder::predicate("hand-free", {"robot"}));
  b.goal(ap::TaskBuilder::predicate("on", {"Cube2", "Cube1"}));
  return b.build();
}

}  // namespace

int main(int argc, char** argv) {
  const bool built = argc == 3 && std::string(argv[1]) == "--built-in";
  if (argc != 3) {
    std::cerr << "usage: embed DOMAIN PROBLEM | embed --built-in MANIPULATION_DOMAIN\n";
    return 2;
  }
  auto task = built ? built_in(argv[2]) : ap::read_task(argv[1], argv[2]);
  if (!task) {
    std::cerr << task.error().to_string() << "\n";
    return 2;
  }
  ap::PlanRequest request;
  request.alias = "optimal";
  request.seconds = 10;
  const ap::PlanResult r = ap::plan(**task, request);
  if (!r.solved()) {
    std::cerr << "no plan: " << ap::to_string(r.status) << "\n";
    for (const ap::Reason& why : r.reasons) std::cerr << "  " << why.message << "\n";
    return 3;
  }
  for (const ap::Transition& step : r.plan) std::cout << ap::step_text(**task, step) << "\n";
  std::cout << "; cost " << ap::plan_cost(**task, r.plan) << ", found by " << r.search << "\n";
  return 0;
}
