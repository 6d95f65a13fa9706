// Tasks from files of either language or from texts, and what their steps
// say (atomplan/planner.h).
#include <memory>
#include <string>
#include <vector>

#include "atomese/reader.h"
#include "atomplan/planner.h"
#include "pddl/pddl.h"
#include "planner/task/task.h"
#include "query/executor.h"

namespace atomplan::planner {

Result<std::shared_ptr<Task>> read_task(const std::string& domain_file, const std::string& problem_file,
                                        const StopFlag* stop) {
  if (!pddl::is_pddl_file(domain_file) && !pddl::is_pddl_file(problem_file)) {
    return load_task({domain_file, problem_file});
  }
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, domain_file, problem_file, stop);
  if (!top) return top.error();
  return make_task(std::move(kb), top.value());
}

Result<std::shared_ptr<Task>> parse_task(std::string_view domain, std::string_view problem, Syntax syntax,
                                         const std::string& domain_name, const std::string& problem_name) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  if (syntax == Syntax::kPddl) {
    auto top = pddl::translate_text(*kb, std::string(domain), std::string(problem), domain_name, problem_name);
    if (!top) return top.error();
    return make_task(std::move(kb), top.value());
  }
  atomese::Evaluator eval(*kb, query::cog_execute());
  std::vector<atomspace::Handle> top;
  eval.set_top_level_sink([&](atomspace::Handle h) { top.push_back(h); });
  if (Status s = eval.load_string(domain, domain_name); !s) return s.error();
  if (Status s = eval.load_string(problem, problem_name); !s) return s.error();
  return make_task(std::move(kb), top);
}

namespace {
const Action& action_of(const Task& task, const Transition& step) {
  return task.actions.at(static_cast<std::size_t>(step.action));
}
}  // namespace

std::string step_text(const Task& task, const Transition& step) {
  return task.step_text(action_of(task, step), step.values);
}

std::string action_name(const Task& task, const Transition& step) { return action_of(task, step).name; }

std::vector<std::string> step_arguments(const Task& task, const Transition& step) {
  std::vector<std::string> names;
  for (atomspace::Handle h : task.step_args(action_of(task, step), step.values)) names.emplace_back(task.kb->name(h));
  return names;
}

double plan_cost(const Task& task, const std::vector<Transition>& plan) { return task.cost(plan); }

}  // namespace atomplan::planner
