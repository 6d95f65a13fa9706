// Fuzz target: the PDDL reader and its translation into QueryLinks, then the
// task built from them. The input is a domain and a problem separated by a
// NUL byte (the seeds are the project's and the benchmarks' PDDL pairs).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "atomspace/atomspace.h"
#include "pddl/pddl.h"
#include "planner/task/diagnose.h"
#include "planner/task/task.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan;
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = text.find('\0');
  std::string domain = text.substr(0, cut);
  std::string problem = cut == std::string::npos ? std::string() : text.substr(cut + 1);
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate_text(*kb, domain, problem, "domain.pddl", "problem.pddl");
  if (!top) return 0;
  auto task = planner::make_task(kb, top.value());
  if (task) (void)planner::diagnose(*task.value());
  return 0;
}
