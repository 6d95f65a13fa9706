#include "planner/grounding/grounded_task.h"

#include <optional>

#include "planner/grounding/reachability.h"

namespace atomplan::planner {

// The phases in order: reachability and groundings (reachability.h), the
// facts numbered and the operators made (operators.cc), the goal as facts,
// the operators that never apply or lead only to dead ends dropped
// (pruning.cc), and the successor index and masks (successors.cc).
Result<std::unique_ptr<GroundedTask>> GroundedTask::ground(const Task& task, std::size_t max_operators,
                                                          StopFlag* stop, std::size_t memory_bytes, bool prune) {
  for (const Action& a : task.actions) {
    if (Status s = grounding_supports(a); !s) return s.error();
  }
  Grounder grounder(task, max_operators, stop, memory_bytes);
  if (Status s = grounder.reach(); !s) return s.error();
  if (Status s = grounder.collect(); !s) return s.error();
  std::unique_ptr<GroundedTask> g(new GroundedTask(task));
  g->number_facts(grounder.reached());
  const absl::flat_hash_set<Handle> statics(task.static_facts.begin(), task.static_facts.end());
  if (Status s = g->make_operators(task, grounder.groundings(), grounder.conditional(), grounder.total(), statics,
                                   [&](const Action& a) -> std::optional<Error> {
                                     if (grounder.out_of_budget()) return grounder.limit_error(a);
                                     return std::nullopt;
                                   });
      !s) {
    return s.error();
  }
  g->set_goal(task, task.goal, statics);
  if (prune && !g->conditional_) g->prune_operators(task, stop);
  g->build_index();
  g->build_masks();
  return g;
}

std::vector<int> GroundedTask::costs(CostType type) const {
  std::vector<int> c(ops_.size());
  for (std::uint32_t o = 0; o < ops_.size(); ++o) c[o] = cost(o, type);
  return c;
}

}  // namespace atomplan::planner
