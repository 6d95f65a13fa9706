// Fuzz target: the plan reader and the validator on the paper's task: any
// text is read as steps or refused with file:line:column, and replaying the
// steps says valid or names the failing step.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "planner/task/task.h"
#include "planner/task/validate.h"

#ifndef ATOMPLAN_SOURCE_DIR
#error "ATOMPLAN_SOURCE_DIR must name the project's folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan;
  static std::shared_ptr<planner::Task> task = [] {
    auto t = planner::load_task({std::string(ATOMPLAN_SOURCE_DIR) + "/domains/manipulation.scm",
                                 std::string(ATOMPLAN_SOURCE_DIR) + "/examples/paper-assembly/problem.scm"});
    if (!t) __builtin_trap();
    return t.value();
  }();
  auto steps = planner::parse_plan(*task, std::string(reinterpret_cast<const char*>(data), size), "fuzz.plan");
  if (!steps) return 0;
  planner::ValidationReport r = planner::validate_plan(*task, steps.value());
  if (r.message.empty()) __builtin_trap();
  return 0;
}
