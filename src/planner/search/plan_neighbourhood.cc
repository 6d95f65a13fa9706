#include "planner/search/plan_neighbourhood.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

#include "planner/search/plan_shortening.h"

namespace atomplan::planner {

PlanNeighbourhoodSearch::PlanNeighbourhoodSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                                                 std::vector<Transition> plan, const ObjectSymmetries* symmetries,
                                                 std::size_t max_states)
    : SearchAlgorithm(task, limits), gt_(grounded), symmetries_(symmetries), max_states_(max_states) {
  plan_ = std::move(plan);
  cost_ = task.search_cost(plan_);
}

bool PlanNeighbourhoodSearch::restart() {
  const std::optional<std::vector<std::uint32_t>> ops = operator_ids(gt_, plan_);
  space_.reset();  // no graph unless the plan is one of this task's
  if (!ops) return false;
  auto space = std::make_unique<GroundedSpace>(task_, gt_, symmetries_);
  space->start();
  std::uint32_t at = 0;
  for (std::uint32_t o : *ops) {
    if (!gt_.applicable(o, space->facts(at))) return false;
    space->generate(at, o);
    at = space->insert_pending(at, o).first;
  }
  if (!space->is_goal(at)) return false;
  space_ = std::move(space);
  next_ = 0;
  edge_begin_.assign(1, 0);
  edges_.clear();
  stats_.states = static_cast<long long>(space_->size());
  return true;
}

SearchStatus PlanNeighbourhoodSearch::step() {
  if (!started_) {
    started_ = true;
    if (plan_.empty() || !restart()) return SearchStatus::kSolved;  // nothing to improve (or not ours): as given
  }
  if (stats_.seconds > limits_.seconds) return at_limit(SearchStatus::kTimeLimit);  // driven by advance()
  const bool exhausted = next_ >= space_->size();
  if (!exhausted && space_->size() < limit_ && edges_.size() < limit_ * kEdgesPerState) {
    const auto id = static_cast<std::uint32_t>(next_++);
    ++stats_.expanded;
    space_->applicable(id, applicable_);
    for (std::uint32_t o : applicable_) {
      ++stats_.generated;
      space_->generate(id, o);
      edges_.emplace_back(space_->insert_pending(id, o).first, o);
    }
    edge_begin_.push_back(edges_.size());
    stats_.states = static_cast<long long>(space_->size());
    return SearchStatus::kInProgress;
  }
  // The round's graph is explored: a cheaper plan starts a new one around
  // itself; else the next round explores twice as far.
  if (cheapest()) {
    if (!restart()) return SearchStatus::kSolved;
    return SearchStatus::kInProgress;
  }
  if (exhausted || limit_ >= max_states_) return SearchStatus::kSolved;
  limit_ = std::min(max_states_, limit_ * 2);
  return SearchStatus::kInProgress;
}

bool PlanNeighbourhoodSearch::cheapest() {
  const std::size_t n = space_->size();
  constexpr long long kUnreached = std::numeric_limits<long long>::max();
  std::vector<long long> dist(n, kUnreached);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> via(n);  // (predecessor, operator)
  using Item = std::pair<long long, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0;
  open.emplace(0, 0);
  std::uint32_t goal = UINT32_MAX;
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d != dist[s]) continue;
    if (d >= cost_) break;  // nothing cheaper than the plan from here on
    if (space_->is_goal(s)) {
      goal = s;
      break;
    }
    if (s >= next_) continue;  // on the frontier: not expanded
    for (std::uint64_t e = edge_begin_[s]; e < edge_begin_[s + 1]; ++e) {
      const auto [t, o] = edges_[e];
      const long long nd = d + space_->cost(o, CostType::kNormal);
      if (nd < dist[t]) {
        dist[t] = nd;
        via[t] = {s, o};
        open.emplace(nd, t);
      }
    }
  }
  if (goal == UINT32_MAX) return false;
  for (std::uint32_t s = goal; s != 0; s = via[s].first) space_->set_parent(s, via[s].first, via[s].second);
  std::vector<Transition> plan = space_->path(goal);
  const long long cost = task_.search_cost(plan);
  if (cost >= cost_) return false;
  plan_ = std::move(plan);
  cost_ = cost;
  ++improvements_;
  return true;
}

std::size_t PlanNeighbourhoodSearch::memory_bytes() const {
  return (space_ ? space_->bytes() : 0) + edges_.capacity() * sizeof(edges_[0]) +
         edge_begin_.capacity() * sizeof(edge_begin_[0]);
}

}  // namespace atomplan::planner
