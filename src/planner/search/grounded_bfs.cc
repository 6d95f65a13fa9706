#include "planner/search/grounded_bfs.h"

#include <algorithm>

#include "planner/search/layers.h"

namespace atomplan::planner {

namespace {

// The bits set in `w`, without the library call that __builtin_popcountll
// is when the compiler may not assume the POPCNT instruction.
int bit_count(std::uint64_t w) {
  w = w - ((w >> 1) & 0x5555555555555555ULL);
  w = (w & 0x3333333333333333ULL) + ((w >> 2) & 0x3333333333333333ULL);
  w = (w + (w >> 4)) & 0x0f0f0f0f0f0f0f0fULL;
  return static_cast<int>((w * 0x0101010101010101ULL) >> 56);
}

// std::equal calls memcmp for a state of two or three words.
bool same_words(const std::uint64_t* a, const std::uint64_t* b, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

}  // namespace

GroundedBreadthFirstSearch::GroundedBreadthFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                                                       const ObjectSymmetries* symmetries, int perimeter)
    : SearchAlgorithm(task, limits), g_(grounded), states_(grounded.words(), symmetries),
      perimeter_depth_(grounded.has_conditional_effects() ? 0 : perimeter) {}  // regression reads unconditional effects

void GroundedBreadthFirstSearch::plan_through(std::uint32_t id, std::uint32_t member) {
  plan_ = states_.path(id, g_);
  for (std::uint32_t o : perimeter_.path_to_goal(member)) {
    plan_.push_back(Transition{g_.operators()[o].action, g_.operators()[o].values});
  }
}

bool GroundedBreadthFirstSearch::reached_goal(std::uint32_t id) {
  if (perimeter_.empty()) {
    if (!g_.is_goal(states_.bits(id))) return false;
    plan_ = states_.path(id, g_);
    return true;
  }
  std::uint32_t member = 0;
  if (!perimeter_.meets_deepest(states_.bits(id), member)) return false;
  plan_through(id, member);
  return true;
}

bool GroundedBreadthFirstSearch::grow_perimeter(std::size_t from, std::size_t to) {
  const bool automatic = perimeter_depth_ == kAutoPerimeter;
  while (perimeter_.can_deepen()) {
    const bool deep_enough = automatic ? perimeter_.deepest_size() * kAutoRatio > to - from
                                       : perimeter_.depth() >= static_cast<unsigned>(perimeter_depth_);
    if (deep_enough) break;
    if (!perimeter_.deepen(automatic ? kMaxAutoLevel : kMaxFixedLevel, limits_.stop)) break;
    stats_.perimeter = static_cast<int>(perimeter_.depth());
    stats_.perimeter_states = perimeter_.size();
    for (std::size_t id = from; id < to; ++id) {
      if ((id & 4095) == 0 && stop_requested(limits_.stop)) return false;
      std::uint32_t member = 0;
      if (perimeter_.meets_deepest(states_.bits(static_cast<std::uint32_t>(id)), member)) {
        plan_through(static_cast<std::uint32_t>(id), member);
        return true;
      }
    }
  }
  return false;
}

SearchStatus GroundedBreadthFirstSearch::step() {
  if (!started_) {
    started_ = true;
    std::vector<std::uint64_t> init = g_.pack(task_.initial);
    std::copy(init.begin(), init.end(), states_.scratch());
    states_.insert(0, 0);
    stats_.states = 1;
    if (!g_.goal_reachable()) return g_.is_goal(states_.bits(0)) ? SearchStatus::kSolved : SearchStatus::kUnsolvable;
    if (g_.goal_is_ground()) {
      FactMutexes mutexes = perimeter_depth_ != 0 ? FactMutexes::compute(g_, init.data()) : FactMutexes{};
      perimeter_ = GoalPerimeter::start(g_, std::move(mutexes));
    }
    if (reached_goal(0)) return SearchStatus::kSolved;
    // The inner loop compiled for the state's size, where it is small.
    const std::size_t w = states_.words(), s = states_.signature_words();
    using Step = SearchStatus (GroundedBreadthFirstSearch::*)();
    static constexpr Step kFixed[4][2] = {
        {&GroundedBreadthFirstSearch::expand<1, 0>, &GroundedBreadthFirstSearch::expand<1, 1>},
        {&GroundedBreadthFirstSearch::expand<2, 0>, &GroundedBreadthFirstSearch::expand<2, 1>},
        {&GroundedBreadthFirstSearch::expand<3, 0>, &GroundedBreadthFirstSearch::expand<3, 1>},
        {&GroundedBreadthFirstSearch::expand<4, 0>, &GroundedBreadthFirstSearch::expand<4, 1>}};
    static_assert(GroundedTask::kDenseWords == 4);
    expand_ = w >= 1 && w <= 4 && s <= 1 ? kFixed[w - 1][s] : &GroundedBreadthFirstSearch::expand<0, 0>;
  }
  return (this->*expand_)();
}

template <std::size_t W, std::size_t S>
SearchStatus GroundedBreadthFirstSearch::expand() {
  if (layer_pos_ == layer_.size()) {  // the next depth (see order_layer)
    const std::size_t from = next_layer_, to = states_.size();
    if (from == to) return SearchStatus::kUnsolvable;
    next_layer_ = to;
    if (perimeter_depth_ != 0 && grow_perimeter(from, to)) return SearchStatus::kSolved;
    // A stop during the growth may leave a level unfinished: nothing more is tested against it.
    if (stop_requested(limits_.stop)) return SearchStatus::kInProgress;
    if (goal_mask_.empty()) {
      goal_mask_.assign(states_.words(), 0);
      if (g_.goal_is_ground()) {
        for (std::uint32_t f : g_.goal_facts()) goal_mask_[f / 64] |= std::uint64_t{1} << (f % 64);
      }
    }
    order_layer(from, to, [&](std::uint32_t i) {
      const std::uint64_t* b = states_.bits(i);
      int held = 0;
      for (std::size_t w = 0; w < goal_mask_.size(); ++w) held += bit_count(b[w] & goal_mask_[w]);
      return held;
    }, layer_);
    layer_pos_ = 0;
  }
  const std::uint32_t id = layer_[layer_pos_++];
  ++stats_.expanded;
  const std::uint64_t* bits = states_.bits(id);
  if constexpr (W != 0) {
    g_.applicable_operators_fixed<W>(bits, applicable_);
  } else {
    g_.applicable_operators(bits, applicable_);
  }
  // The state this one came from: the successor that undoes the step is a
  // known duplicate, told by comparing the words, before any hashing.
  const std::uint64_t* back = id != 0 ? states_.bits(states_.parent(id)) : nullptr;
  const std::size_t words = W != 0 ? W : states_.words();
  states_.begin_batch(applicable_.size());
  stats_.generated += applicable_.size();
  std::size_t n = 0;
  for (std::size_t k = 0; k < applicable_.size(); ++k) {
    // A state with very many successors (thousands of objects) is a long
    // step: a stop is honoured inside it.
    if ((k & 1023) == 1023 && stop_requested(limits_.stop)) return SearchStatus::kInProgress;
    const std::uint32_t o = applicable_[k];
    std::uint64_t* next = states_.batch(n);
    if constexpr (W != 0) {
      g_.apply_fixed<W>(o, bits, next);
    } else {
      g_.apply(o, bits, next);
    }
    if (back != nullptr && same_words(next, back, words)) continue;
    states_.stage_fixed<W, S>(n, id, o);
    applicable_[n++] = o;
  }
  if (states_.large()) {  // a table beyond the caches: its misses overlap
    for (std::size_t k = 0; k < n; ++k) states_.fetch_staged(k);
  }
  for (std::size_t k = 0; k < n; ++k) {
    auto [sid, fresh] = states_.insert_staged_fixed<W, S>(k, id, applicable_[k]);
    if (!fresh) continue;
    ++stats_.states;
    if (reached_goal(sid)) return SearchStatus::kSolved;
  }
  return SearchStatus::kInProgress;
}

}  // namespace atomplan::planner
