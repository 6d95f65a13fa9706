// BreadthFirstSearch: breadth-first graph search on any successor generator
// (the lifted engine): duplicate detection over canonical states (sorted
// fluent lists); complete, and optimal in the number of actions. The goal
// test is done when a state is generated.
#pragma once

#include <deque>
#include <vector>

#include "planner/search/search_algorithm.h"
#include "planner/search/state_registry.h"
#include "planner/task/successors.h"

namespace atomplan::planner {

class BreadthFirstSearch : public SearchAlgorithm {
 public:
  BreadthFirstSearch(const Task& task, SuccessorGenerator& gen, SearchLimits limits);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  void extract_plan(std::uint32_t goal);
  SuccessorGenerator& gen_;
  StateRegistry registry_;
  std::vector<std::uint32_t> parent_;
  std::deque<Transition> via_;  // grows in blocks, never copied whole (see StateRegistry)
  std::size_t via_values_bytes_ = 0;
  // The layer being expanded (one depth's ids, see order_layer in
  // search.cc) and where the next one starts.
  std::vector<std::uint32_t> layer_;
  std::size_t layer_pos_ = 0, next_layer_ = 0;
  bool started_ = false;
  std::vector<Transition> transitions_;
  std::vector<State> successors_;
};

}  // namespace atomplan::planner
