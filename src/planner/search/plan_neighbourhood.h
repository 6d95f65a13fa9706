// PlanNeighbourhoodSearch: cheaper plans around a plan (Nakhost & Müller's
// plan neighbourhood graph search, ICAPS 2010).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_space.h"
#include "planner/analysis/symmetry.h"

namespace atomplan::planner {

// The states of a plan, and a breadth-first exploration from all of them at
// once (the plan's states are depth 0, their successors depth 1, and so
// on), make a graph: its cheapest path from the start to a goal state is a
// plan at most as costly as the given one, often much cheaper where a
// satisficing search took detours (gripper: one ball a trip where the
// robot has two hands). The exploration stops at a number of states that
// doubles each round, from kFirstStates to `max_states` (or at
// kEdgesPerState times as many transitions, which the graph keeps); after each round
// a cheapest path is found (Dijkstra over the operators' costs); a cheaper
// plan restarts the exploration around itself. Ends (solved, with the best
// plan, the given one if nothing cheaper was found) when a round explores
// every state reachable or reaches `max_states`, or at a limit (its
// seconds counted by run(), or from its first advance() when an anytime
// search drives it): the best plan so far, with this round's graph searched.
//
// On the grounded engine only; states are merged by `symmetries` when
// given (the plans stay real paths: GroundedSpace::path).
class PlanNeighbourhoodSearch : public SearchAlgorithm {
 public:
  static constexpr std::size_t kFirstStates = 1000;
  static constexpr std::size_t kMaxStates = std::size_t{1} << 21;
  static constexpr std::size_t kEdgesPerState = 8;
  // `plan` must be a plan of `grounded`'s operators from the task's initial state.
  PlanNeighbourhoodSearch(const Task& task, GroundedTask& grounded, SearchLimits limits, std::vector<Transition> plan,
                          const ObjectSymmetries* symmetries = nullptr, std::size_t max_states = kMaxStates);
  int improvements() const { return improvements_; }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;
  // A limit ends the search with the best plan so far (the given one at
  // least), after a last look at this round's graph.
  SearchStatus at_limit(SearchStatus) override {
    if (space_) cheapest();
    return SearchStatus::kSolved;
  }

 private:
  // A new graph: the plan's states.
  bool restart();
  // A cheapest path to a goal in the graph; true (and plan_ replaced) when
  // cheaper than plan_.
  bool cheapest();

  GroundedTask& gt_;
  const ObjectSymmetries* symmetries_;
  std::size_t max_states_;
  std::size_t limit_ = kFirstStates;
  std::unique_ptr<GroundedSpace> space_;
  std::size_t next_ = 0;  // the next state to expand (states are numbered breadth-first)
  // Out-edges of expanded state i: edges_[edge_begin_[i] .. edge_begin_[i + 1]), (successor, operator).
  std::vector<std::uint64_t> edge_begin_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
  std::vector<std::uint32_t> applicable_;
  long long cost_ = 0;  // plan_'s, in search units
  int improvements_ = 0;
  bool started_ = false;
};

}  // namespace atomplan::planner
