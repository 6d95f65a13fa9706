// AnytimeSearch: a first plan, then weighted A* for shorter ones (LAMA).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/heuristic.h"
#include "planner/search/plan_neighbourhood.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_space.h"

namespace atomplan::planner {

// An anytime search, as LAMA: a first plan from `first`, then weighted A*
// searches (weights 5, 3, 2, 1 by default; g the plans' cost, the heuristic
// from `make_h`) that look only for cheaper plans,
// until the last one ends or a limit is reached; the best plan is kept and
// reported through on_plan as it improves. Each weighted A* runs on a new
// space from `make_space`; with a grounded task, each better plan is first
// shortened on it (plan_shortening.h), a tighter bound for the next search.
// With `improve` (set_improver), each plan a search finds is then given to
// the plan neighbourhood search it makes (plan_neighbourhood.h) before the
// next weighted A*; each cheaper plan that finds is the new best at once.
class AnytimeSearch : public SearchAlgorithm {
 public:
  using HeuristicMaker = std::function<std::unique_ptr<Heuristic>()>;
  using SpaceMaker = std::function<std::unique_ptr<StateSpace>()>;
  using Improver = std::function<std::unique_ptr<PlanNeighbourhoodSearch>(const std::vector<Transition>&)>;
  AnytimeSearch(const Task& task, GroundedTask* grounded, SearchLimits limits, std::unique_ptr<SearchAlgorithm> first,
                HeuristicMaker make_h, SpaceMaker make_space, std::vector<int> weights = {5, 3, 2, 1});
  void set_on_plan(std::function<void(const std::vector<Transition>&, const SearchStatistics&)> f) override {
    on_plan_ = std::move(f);
  }
  void set_improver(Improver improve) { improve_ = std::move(improve); }
  int improvements() const { return improvements_; }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override { return current_ ? current_->memory() : 0; }
  SearchStatus at_limit(SearchStatus limit) override { return plan_.empty() ? limit : SearchStatus::kSolved; }

 private:
  GroundedTask* gt_;
  std::unique_ptr<SearchAlgorithm> current_;
  HeuristicMaker make_h_;
  SpaceMaker make_space_;
  std::vector<int> weights_;
  std::size_t next_weight_ = 0;
  Improver improve_;
  PlanNeighbourhoodSearch* improver_ = nullptr;  // current_, when it is improve_'s
  int improver_seen_ = 0;                        // its improvements taken
  // Takes `plan` as the best if it is cheaper (or as cheap and shorter).
  bool offer(const std::vector<Transition>& plan);
  SearchStatistics done_;  // of the searches that ended
  int improvements_ = 0;
  std::function<void(const std::vector<Transition>&, const SearchStatistics&)> on_plan_;
};

}  // namespace atomplan::planner
