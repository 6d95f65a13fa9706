// PaperSearch: the algorithm of Thiella et al. (AIRO 2021, section 3) as
// written: a breadth-first *tree* search whose nodes are child AtomSpaces of
// their parents; each action is executed "without parameters" in a temporary
// child space to find its objects, then applied object by object "with
// parameters" in a new child; actions follow the domain's `follows`
// alternation; a node that repeats a state of its own branch is dropped.
// Each child space holds the successor as PDDL defines it (the other
// searches' and the validator's semantics). It
// exists to reproduce the paper and to measure the gain.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planner/search/search_algorithm.h"
#include "planner/task/successors.h"

namespace atomplan::planner {

class PaperSearch : public SearchAlgorithm {
 public:
  PaperSearch(const Task& task, LiftedSuccessorGenerator& gen, SearchLimits limits);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  struct Node {
    std::int32_t parent;
    std::int32_t action;
    std::uint32_t values_begin;
    std::uint32_t fluents_begin, fluents_end;
  };
  std::shared_ptr<AtomSpace> frame_of(std::size_t node);
  // Makes `frame` (a child of the space holding `before`) hold `after`.
  static void hold_successor(AtomSpace& frame, const State& before, const State& after);
  State fluents_of(std::size_t node) const;
  bool repeats_branch(const State& s, std::int32_t parent) const;

  LiftedSuccessorGenerator& lifted_;
  std::shared_ptr<AtomSpace> base_;  // the knowledge base with only its facts visible
  std::vector<Node> nodes_;
  std::vector<Handle> values_;
  std::vector<Handle> fluents_;
  std::size_t next_ = 0;
};

}  // namespace atomplan::planner
