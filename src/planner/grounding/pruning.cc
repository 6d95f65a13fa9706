// The operators that no reachable state applies, and those that lead only to
// dead ends, dropped after the grounding (GroundedTask::prune_operators).
#include <algorithm>

#include "planner/grounding/grounded_task.h"
#include "planner/grounding/mutexes.h"

namespace atomplan::planner {

void GroundedTask::prune_operators(const Task& task, const StopFlag* stop) {
  // The delete relaxation reaches operators whose preconditions no state
  // ever holds together (parking: a car behind another car and at a curb);
  // h^2 finds many of them (mutexes.h), and they go: fewer operators for
  // every heuristic, and relaxed plans that do not use them. Then the
  // operators that need or add a fact from which the goal cannot be reached
  // (FactMutexes::dead_ends): no plan uses them, and a search no longer
  // evaluates the dead ends they lead to. Not with conditional effects (h^2
  // here ignores them), nor where the pairs would take more than
  // kPruneBytes or the fixpoint more than kPruneWork a round.
  const std::size_t n = facts_.size();
  if (n == 0 || n * n / 8 > kPruneBytes || ops_.size() * n > kPruneWork) return;
  const std::vector<std::uint64_t> init = pack(task.initial);
  const FactMutexes mutexes = FactMutexes::compute(*this, init.data(), kPruneWork, stop);
  if (!mutexes.computed()) return;
  auto kept = std::remove_if(ops_.begin(), ops_.end(), [&](const Operator& o) { return !mutexes.possible(o.pre); });
  pruned_ = static_cast<std::size_t>(ops_.end() - kept);
  ops_.erase(kept, ops_.end());
  if (!goal_is_ground_ || !goal_reachable_) return;
  const std::vector<std::uint32_t> dead = mutexes.dead_ends(*this, goal_pos_, init.data(), kPruneWork, stop);
  if (dead.empty()) return;
  std::vector<char> is_dead(n, 0);
  for (std::uint32_t f : dead) is_dead[f] = 1;
  auto touches = [&](const std::vector<std::uint32_t>& facts) {
    return std::any_of(facts.begin(), facts.end(), [&](std::uint32_t f) { return is_dead[f] != 0; });
  };
  kept = std::remove_if(ops_.begin(), ops_.end(), [&](const Operator& o) { return touches(o.pre) || touches(o.add); });
  dead_end_ops_ = static_cast<std::size_t>(ops_.end() - kept);
  ops_.erase(kept, ops_.end());
}

}  // namespace atomplan::planner
