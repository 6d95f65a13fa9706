#include "planner/search/anytime.h"

#include <algorithm>
#include <limits>

#include "planner/plan_shortening.h"
#include "planner/search/best_first.h"

namespace atomplan::planner {

AnytimeSearch::AnytimeSearch(const Task& task, GroundedTask* grounded, SearchLimits limits,
                             std::unique_ptr<SearchAlgorithm> first, HeuristicMaker make_h, SpaceMaker make_space,
                             std::vector<int> weights)
    : SearchAlgorithm(task, limits),
      gt_(grounded),
      current_(std::move(first)),
      make_h_(std::move(make_h)),
      make_space_(std::move(make_space)),
      weights_(std::move(weights)) {}

SearchStatus AnytimeSearch::step() {
  if (!current_) return plan_.empty() ? SearchStatus::kUnsolvable : SearchStatus::kSolved;
  SearchStatus s = current_->advance();
  combine_statistics(done_, current_->statistics());
  if (s == SearchStatus::kInProgress) return s;
  done_.expanded = stats_.expanded;
  done_.generated = stats_.generated;
  done_.states = stats_.states;
  if (s == SearchStatus::kSolved &&
      (plan_.empty() || task_.search_cost(current_->plan()) < task_.search_cost(plan_) ||
       (task_.search_cost(current_->plan()) == task_.search_cost(plan_) && current_->plan().size() < plan_.size()))) {
    plan_ = gt_ ? shorten_plan(*gt_, task_, current_->plan()) : current_->plan();  // a tighter bound for the next
    ++improvements_;
    if (on_plan_) on_plan_(plan_, stats_);
  } else if (plan_.empty()) {
    return s;  // no first plan: as the first search says
  }
  current_.reset();
  const long long cost = task_.search_cost(plan_);
  if (next_weight_ >= weights_.size() || cost == 0) return SearchStatus::kSolved;
  auto next = std::make_unique<BestFirstSearch>(task_, make_space_(), limits_, BestFirstSearch::Kind::kAStar, make_h_());
  next->set_weight(weights_[next_weight_++]);
  next->set_bound(static_cast<std::uint32_t>(std::min<long long>(cost, std::numeric_limits<std::uint32_t>::max())));
  current_ = std::move(next);
  return SearchStatus::kInProgress;
}

}  // namespace atomplan::planner
