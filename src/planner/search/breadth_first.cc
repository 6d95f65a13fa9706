#include "planner/search/breadth_first.h"
#include "planner/search/registry.h"
#include "planner/search/grounded_bfs.h"

#include <algorithm>

#include "planner/search/layers.h"

namespace atomplan::planner {

BreadthFirstSearch::BreadthFirstSearch(const Task& task, SuccessorGenerator& gen, SearchLimits limits)
    : SearchAlgorithm(task, limits), gen_(gen) {}

std::size_t BreadthFirstSearch::memory_bytes() const {
  return registry_.bytes() + parent_.capacity() * 4 + via_.size() * sizeof(Transition) + via_values_bytes_;
}

void BreadthFirstSearch::extract_plan(std::uint32_t goal) {
  for (std::uint32_t s = goal; s != 0; s = parent_[s]) plan_.push_back(via_[s]);
  std::reverse(plan_.begin(), plan_.end());
}


SearchStatus BreadthFirstSearch::step() {
  if (!started_) {
    started_ = true;
    registry_.insert(task_.initial);
    parent_.push_back(0);
    via_.emplace_back();
    stats_.states = 1;
    if (gen_.is_goal(task_.initial)) return SearchStatus::kSolved;
  }
  if (layer_pos_ == layer_.size()) {  // the next depth (see order_layer)
    const std::size_t from = next_layer_, to = registry_.size();
    if (from == to) return SearchStatus::kUnsolvable;
    next_layer_ = to;
    // By the goal's facts; a goal with variables orders nothing.
    const bool ground = task_.goal.is_ground();
    const std::vector<Handle>& goal = task_.goal.constant_clauses();
    order_layer(from, to, [&](std::uint32_t i) {
      if (!ground) return 0;
      const State st = registry_.get(i);
      int held = 0;
      for (Handle h : goal) held += std::binary_search(st.begin(), st.end(), h) ? 1 : 0;
      return held;
    }, layer_);
    layer_pos_ = 0;
  }
  const std::uint32_t id = layer_[layer_pos_++];
  State s = registry_.get(id);
  transitions_.clear();
  successors_.clear();
  gen_.expand(s, transitions_, successors_);
  ++stats_.expanded;
  for (std::size_t i = 0; i < successors_.size(); ++i) {
    ++stats_.generated;
    auto [sid, fresh] = registry_.insert(successors_[i]);
    if (!fresh) continue;
    parent_.push_back(id);
    via_values_bytes_ += transitions_[i].values.capacity() * sizeof(Handle);
    via_.push_back(std::move(transitions_[i]));
    ++stats_.states;
    if (gen_.is_goal(successors_[i])) {
      extract_plan(sid);
      return SearchStatus::kSolved;
    }
  }
  return SearchStatus::kInProgress;
}

SearchEntry bfs_search() {
  return {{.name = "bfs",
           .syntax = "bfs",
           .description = "breadth-first graph search: complete, optimal in plan length (the default)",
           .properties = {.optimal = true}},
          [](const SearchSpec&, const SearchContext& c) -> Result<std::unique_ptr<SearchAlgorithm>> {
            if (!c.lifted_engine()) {
              return std::unique_ptr<SearchAlgorithm>(std::make_unique<GroundedBreadthFirstSearch>(
                  c.task, *c.grounded, c.limits, c.symmetries, c.perimeter));
            }
            return std::unique_ptr<SearchAlgorithm>(std::make_unique<BreadthFirstSearch>(c.task, *c.lifted, c.limits));
          }};
}

}  // namespace atomplan::planner
