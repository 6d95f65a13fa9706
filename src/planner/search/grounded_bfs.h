// GroundedBreadthFirstSearch: breadth-first search on packed states, with a
// goal perimeter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/analysis/perimeter.h"
#include "planner/search/packed_states.h"
#include "planner/search/search_algorithm.h"
#include "planner/analysis/symmetry.h"

namespace atomplan::planner {

// Breadth-first graph search on the grounded engine's packed states: the
// same algorithm as BreadthFirstSearch (same plans), at a fraction of the cost.
class GroundedBreadthFirstSearch : public SearchAlgorithm {
 public:
  // With `symmetries`, duplicates are detected on canonical forms (fewer
  // states, the same plan length); the states stored are those reached.
  // With a goal without variables, the goal is regressed into a perimeter
  // of partial states (see perimeter.h) that new states are tested against:
  // `perimeter` levels deep, grown at the start (0: the goal alone, plain
  // breadth-first search), or, with kAutoPerimeter, grown a level whenever
  // its deepest level is smaller than the layer of states about to be
  // expanded (bidirectional breadth-first search). The same plan length.
  static constexpr int kAutoPerimeter = planner::kAutoPerimeter;
  static constexpr int kDefaultPerimeter = kAutoPerimeter;
  // The most partial states a level may hold, grown at the start or as
  // needed. Grown as needed, the perimeter deepens while its deepest level
  // is at most 1/kAutoRatio of the layer (regressing a partial state costs
  // about as much as expanding 10-20 states: blocks 6-0 to 11-0 and the
  // paper task were fastest with 8-16).
  static constexpr std::size_t kMaxFixedLevel = 4096, kMaxAutoLevel = std::size_t{1} << 19, kAutoRatio = 16;
  GroundedBreadthFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                             const ObjectSymmetries* symmetries = nullptr, int perimeter = 0);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override { return states_.bytes() + perimeter_.bytes(); }

 private:
  // One expansion, for states of W words and keys of S more (see
  // PackedStates::stage_fixed); step() picks the instance once.
  template <std::size_t W, std::size_t S>
  SearchStatus expand();
  SearchStatus (GroundedBreadthFirstSearch::*expand_)() = nullptr;

  // A new state `id` that is the goal or meets the perimeter's deepest
  // level: the plan through it.
  bool reached_goal(std::uint32_t id);
  // Before the layer of states [from, to) is expanded: grows the perimeter
  // as the setting asks, testing the layer against each new level; true when
  // one of them meets it (the plan is set).
  bool grow_perimeter(std::size_t from, std::size_t to);
  void plan_through(std::uint32_t id, std::uint32_t member);

  GroundedTask& g_;
  PackedStates states_;
  int perimeter_depth_;
  GoalPerimeter perimeter_;
  std::vector<std::uint32_t> applicable_;
  // The layer being expanded (the ids of one depth, most goal facts first)
  // and where the next one starts.
  std::vector<std::uint32_t> layer_;
  std::size_t layer_pos_ = 0, next_layer_ = 0;
  std::vector<std::uint64_t> goal_mask_;
  bool started_ = false;
};

}  // namespace atomplan::planner
