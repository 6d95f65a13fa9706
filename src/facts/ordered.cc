#include "facts/ordered.h"

#include <algorithm>

#include "planner/task/successors.h"

namespace atomplan::facts {

std::vector<Fact> facts_after(const planner::Task& task, const std::vector<Fact>& before,
                              const std::vector<planner::Transition>& plan) {
  planner::LiftedSuccessorGenerator gen(task);
  planner::State s = task.initial;
  for (const planner::Transition& t : plan) s = gen.apply(s, t);

  std::vector<Fact> after;
  for (const Fact& f : before) {
    const atomspace::Handle h = fact_atom(*task.kb, f);
    if (!task.is_fluent(h)) after.push_back(f);
  }
  // A state's facts are interned in the table, not in the space: the
  // space takes them (the task is planned no more) to be read as facts.
  for (atomspace::Handle h : s) {
    auto f = atom_fact(*task.kb, task.kb->add(h));
    if (f && std::find(after.begin(), after.end(), *f) == after.end()) after.push_back(std::move(*f));
  }
  return after;
}

Result<std::vector<StepPlan>> plan_in_order(const std::string& domain, const std::vector<Fact>& facts,
                                            const std::vector<std::vector<Fact>>& goals,
                                            const std::function<planner::PlanResult(const planner::Task&)>& plan_one) {
  std::vector<StepPlan> out;
  std::vector<Fact> now = facts;
  for (const std::vector<Fact>& goal : goals) {
    auto task = fact_task(domain, now, goal);
    if (!task) return task.error();
    StepPlan step{goal, task.value(), plan_one(*task.value())};
    const bool solved = step.result.solved();
    if (solved) now = facts_after(*step.task, now, step.result.plan);
    out.push_back(std::move(step));
    if (!solved) break;
  }
  return out;
}

}  // namespace atomplan::facts
