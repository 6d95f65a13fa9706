#include "planner/search/anytime.h"
#include "planner/search/registry.h"
#include "planner/search/hill_climbing.h"

#include <algorithm>
#include <limits>

#include "planner/search/plan_shortening.h"
#include "planner/search/best_first.h"
#include "planner/search/plan_neighbourhood.h"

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

bool AnytimeSearch::offer(const std::vector<Transition>& plan) {
  if (!plan_.empty()) {
    const long long cost = task_.search_cost(plan), best = task_.search_cost(plan_);
    if (cost > best || (cost == best && plan.size() >= plan_.size())) return false;
  }
  plan_ = gt_ ? shorten_plan(*gt_, task_, plan) : plan;  // a tighter bound for the next
  ++improvements_;
  if (on_plan_) on_plan_(plan_, stats_);
  return true;
}

SearchStatus AnytimeSearch::step() {
  if (!current_) return plan_.empty() ? SearchStatus::kUnsolvable : SearchStatus::kSolved;
  SearchStatus s = current_->advance();
  combine_statistics(done_, current_->statistics());
  if (improver_ != nullptr && improver_->improvements() > improver_seen_) {
    // A better plan from the neighbourhood counts at once (a stop keeps it).
    improver_seen_ = improver_->improvements();
    offer(improver_->plan());
  }
  if (s == SearchStatus::kInProgress) return s;
  done_.expanded = stats_.expanded;
  done_.generated = stats_.generated;
  done_.states = stats_.states;
  const bool fresh = s == SearchStatus::kSolved && improver_ == nullptr && offer(current_->plan());
  if (plan_.empty()) return s;  // no first plan: as the first search says
  current_.reset();
  const bool was_improving = improver_ != nullptr;
  improver_ = nullptr;
  if (fresh && improve_ && !was_improving) {  // a search's plan: improved around itself first
    auto next = improve_(plan_);
    improver_ = next.get();
    improver_seen_ = 0;
    current_ = std::move(next);
    return SearchStatus::kInProgress;
  }
  const long long cost = task_.search_cost(plan_);
  if (next_weight_ >= weights_.size() || cost == 0) return SearchStatus::kSolved;
  auto next = std::make_unique<BestFirstSearch>(task_, make_space_(), limits_, BestFirstSearch::Kind::kAStar, make_h_());
  next->set_weight(weights_[next_weight_++]);
  next->set_bound(static_cast<std::uint32_t>(std::min<long long>(cost, std::numeric_limits<std::uint32_t>::max())));
  current_ = std::move(next);
  return SearchStatus::kInProgress;
}

namespace {
Result<std::unique_ptr<SearchAlgorithm>> make_anytime(const SearchSpec& spec, const SearchContext& c) {
  auto ehc = make_climbing(spec, c);
  if (!ehc) return ehc.error();
  const std::string first = spec.heuristics[0];
  // What the later searches are made of: copies of the context's pointers.
  SearchContext later = c;
  auto make_h = [later, first]() { return std::move(later.heuristic(first, CostType::kPlusOne).value()); };
  auto make_space = [later]() { return later.space(); };
  auto anytime = std::make_unique<AnytimeSearch>(c.task, c.grounded, c.limits, std::move(ehc.value()), make_h, make_space);
  if (!c.lifted_engine()) {
    // Each plan found is first improved around itself, for at most a fifth of the time.
    anytime->set_improver([later](const std::vector<Transition>& plan) {
      SearchLimits limits = later.limits;
      limits.seconds /= 5;
      return std::make_unique<PlanNeighbourhoodSearch>(later.task, *later.grounded, limits, plan, later.symmetries);
    });
  }
  return std::unique_ptr<SearchAlgorithm>(std::move(anytime));
}

}  // namespace

SearchEntry anytime_search() {
  return {{.name = "anytime",
           .syntax = "anytime(H())",
           .description = "a first plan by ehc(H()), then cheaper plans until the time limit: each plan found "
                          "improved in its neighbourhood graph (grounded engine), then weighted A* (w = 5, 3, 2, 1; g "
                          "the plan's cost, H with cost=plusone)",
           .properties = {.takes_heuristic = true, .anytime = true, .type_based_option = true}},
          make_anytime};
}

}  // namespace atomplan::planner
