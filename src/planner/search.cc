#include "planner/search.h"

#include "planner/plan_shortening.h"

#include <algorithm>

#include "query/executor.h"
#include "query/matcher.h"

namespace atomplan::planner {

namespace types = atomspace::types;
using Clock = std::chrono::steady_clock;

std::string to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::kInProgress: return "in progress";
    case SearchStatus::kSolved: return "solved";
    case SearchStatus::kUnsolvable: return "unsolvable";
    case SearchStatus::kTimeLimit: return "time limit";
    case SearchStatus::kMemoryLimit: return "memory limit";
    case SearchStatus::kExpansionLimit: return "expansion limit";
    case SearchStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

SearchStatus SearchAlgorithm::run() {
  const auto start = Clock::now();
  auto last_progress = start;
  const std::size_t table_at_start = task_.kb->table().bytes_used();
  auto held = [&] {
    const std::size_t table = task_.kb->table().bytes_used();
    return memory_bytes() + (table > table_at_start ? table - table_at_start : 0);
  };
  SearchStatus status = SearchStatus::kInProgress;
  // The clock is read every `stride` steps, the stride adapted so that
  // checks come about every millisecond whatever a step costs (a blind
  // search's step takes a microsecond, an A* step with LM-cut on a large
  // task milliseconds): a limit is overshot by a few milliseconds at most.
  long long stride = 1, next_check = 0;
  auto last_check = start;
  auto limit = [&](SearchStatus why) {
    ended_at_limit_ = true;
    return at_limit(why);
  };
  for (long long n = 0; status == SearchStatus::kInProgress; ++n) {
    // Every step: the flag alone (a signal, the caller, the grounding's
    // memory); the deadline with the clock checks below.
    if (limits_.stop != nullptr && (limits_.stop->flagged() || (n == next_check && limits_.stop->requested()))) {
      const StopReason why = limits_.stop->reason();
      stats_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      status = limit(why == StopReason::kTime     ? SearchStatus::kTimeLimit
                     : why == StopReason::kMemory ? SearchStatus::kMemoryLimit
                                                  : SearchStatus::kInterrupted);
      break;
    }
    if (limits_.max_expansions >= 0 && stats_.expanded >= limits_.max_expansions) {
      status = limit(SearchStatus::kExpansionLimit);
      break;
    }
    if (n == next_check) {
      auto now = Clock::now();
      const double since = std::chrono::duration<double>(now - last_check).count();
      if (since < 0.0005 && stride < 4096) stride *= 2;
      if (since > 0.002 && stride > 1) stride /= 2;
      next_check = n + stride;
      last_check = now;
      stats_.seconds = std::chrono::duration<double>(now - start).count();
      if (stats_.seconds > limits_.seconds) {
        status = limit(SearchStatus::kTimeLimit);
        break;
      }
      const std::size_t used = held();
      stats_.peak_bytes = std::max(stats_.peak_bytes, used);
      if (used > limits_.memory_bytes) {
        status = limit(SearchStatus::kMemoryLimit);
        break;
      }
      if (progress_ && now - last_progress > std::chrono::seconds(1)) {
        progress_(stats_);
        last_progress = now;
      }
    }
    status = step();
  }
  stats_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  stats_.peak_bytes = std::max(stats_.peak_bytes, held());
  return status;
}

// ---------------------------------------------------------------- registry

namespace {
std::size_t hash_span(std::span<const Handle> s) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ s.size();
  for (Handle x : s) {
    h ^= x.id + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  }
  return static_cast<std::size_t>(h ^ (h >> 29));
}
}  // namespace

StateRegistry::StateRegistry() : index_(0, Hash{this}, Eq{this}) {}

std::size_t StateRegistry::Hash::operator()(std::uint32_t id) const { return hash_span(r->slice(id)); }
std::size_t StateRegistry::Hash::operator()(std::span<const Handle> s) const { return hash_span(s); }
bool StateRegistry::Eq::operator()(std::uint32_t a, std::span<const Handle> s) const {
  auto x = r->slice(a);
  return std::equal(x.begin(), x.end(), s.begin(), s.end());
}

std::pair<std::uint32_t, bool> StateRegistry::insert(const State& s) {
  std::span<const Handle> key(s);
  auto it = index_.find(key);
  if (it != index_.end()) return {*it, false};
  auto id = static_cast<std::uint32_t>(size());
  if (chunks_.empty() || used_ + s.size() > chunk_sizes_.back()) {
    const std::size_t n = std::max(kChunk, s.size());
    chunks_.push_back(std::make_unique_for_overwrite<Handle[]>(n));
    chunk_sizes_.push_back(n);
    used_ = 0;
  }
  std::copy(s.begin(), s.end(), chunks_.back().get() + used_);
  where_.push_back(Where{static_cast<std::uint32_t>(chunks_.size() - 1), static_cast<std::uint32_t>(used_),
                         static_cast<std::uint32_t>(s.size())});
  used_ += s.size();
  index_.insert(id);
  return {id, true};
}

State StateRegistry::get(std::uint32_t id) const {
  auto x = slice(id);
  return State(x.begin(), x.end());
}

std::size_t StateRegistry::bytes() const {
  std::size_t chunks = 0;
  for (std::size_t n : chunk_sizes_) chunks += n * sizeof(Handle);
  return chunks + where_.capacity() * sizeof(Where) + index_.capacity() * 5;
}

// ---------------------------------------------------------------- BFS

BreadthFirstSearch::BreadthFirstSearch(const Task& task, SuccessorGenerator& gen, SearchLimits limits)
    : SearchAlgorithm(task, limits), gen_(gen) {}

std::size_t BreadthFirstSearch::memory_bytes() const {
  return registry_.bytes() + parent_.capacity() * 4 + via_.size() * sizeof(Transition) + via_values_bytes_;
}

void BreadthFirstSearch::extract_plan(std::uint32_t goal) {
  for (std::uint32_t s = goal; s != 0; s = parent_[s]) plan_.push_back(via_[s]);
  std::reverse(plan_.begin(), plan_.end());
}

namespace {

// The ids [from, to) of one breadth-first layer, in the order in which it is
// expanded: most goal facts held first, ties in the order reached. Any order
// within a layer keeps breadth-first search complete and optimal (a goal is
// tested when generated); this one tends to reach the goal early in the last.
template <typename Held>
void order_layer(std::size_t from, std::size_t to, Held held, std::vector<std::uint32_t>& out) {
  // A counting sort: a layer's held counts are few and small.
  std::vector<std::uint32_t> count;
  std::vector<std::uint32_t>& key = out;  // each id's count first, then the ids in order
  key.resize(to - from);
  for (std::size_t i = from; i < to; ++i) {
    const auto h = static_cast<std::uint32_t>(held(static_cast<std::uint32_t>(i)));
    key[i - from] = h;
    if (h >= count.size()) count.resize(h + 1, 0);
    ++count[h];
  }
  std::uint32_t start = 0;  // most held first
  for (std::size_t h = count.size(); h-- > 0;) {
    const std::uint32_t c = count[h];
    count[h] = start;
    start += c;
  }
  std::vector<std::uint32_t> ids(to - from);
  for (std::size_t i = from; i < to; ++i) ids[count[key[i - from]]++] = static_cast<std::uint32_t>(i);
  out.swap(ids);
}

}  // namespace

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

// ---------------------------------------------------------------- packed states

PackedStates::PackedStates(std::size_t words, const ObjectSymmetries* symmetries)
    : words_(words),
      symmetries_(symmetries != nullptr && !symmetries->empty() ? symmetries : nullptr),
      key_words_(symmetries_ ? symmetries_->key_words() : words),
      sig_words_(key_words_ - words),
      outside_(symmetries_ ? symmetries_->outside() : nullptr),
      data_(words),
      sigs_(std::max<std::size_t>(sig_words_, 1)),
      links_(2),
      scratch_(words),
      key_scratch_(key_words_),
      slots_(std::size_t{1} << 10, 0),
      log_capacity_(10) {}

template <std::size_t W, std::size_t S>
std::uint64_t PackedStates::hash_words(const std::uint64_t* w) const {
  const std::size_t n = W != 0 ? W + S : key_words_;
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h = (h ^ w[i]) * 0x9e3779b97f4a7c15ULL;
    h ^= h >> 29;
  }
  return h * 0xbf58476d1ce4e5b9ULL;
}

std::size_t PackedStates::bytes() const {
  return data_.bytes() + (symmetries_ ? sigs_.bytes() : 0) + links_.bytes() + slots_.capacity() * sizeof(std::uint64_t);
}

template <std::size_t W, std::size_t S>
bool PackedStates::same_key(std::uint32_t id, const std::uint64_t* key) const {
  const std::size_t words = W != 0 ? W : words_;
  const std::uint64_t* b = data_[id];
  if (W != 0 ? S == 0 : symmetries_ == nullptr) {
    for (std::size_t i = 0; i < words; ++i) {
      if (b[i] != key[i]) return false;
    }
    return true;
  }
  std::uint64_t differ = 0;  // a few words: compared at once, without a branch each
  for (std::size_t i = 0; i < words; ++i) differ |= (b[i] & outside_[i]) ^ key[i];
  const std::uint64_t* sig = sigs_[id];
  const std::size_t sig_words = W != 0 ? S : sig_words_;
  for (std::size_t i = 0; i < sig_words; ++i) differ |= sig[i] ^ key[words + i];
  return differ == 0;
}

void PackedStates::grow() {
  const unsigned log = log_capacity_ + 1;
  std::vector<std::uint64_t> bigger(std::size_t{1} << log, 0);
  const std::size_t mask = bigger.size() - 1;
  for (std::uint64_t slot : slots_) {
    if (slot == 0) continue;
    std::size_t i = static_cast<std::size_t>(slot >> (64 - log));
    while (bigger[i] != 0) i = (i + 1) & mask;
    bigger[i] = slot;
  }
  slots_.swap(bigger);
  log_capacity_ = log;
}

template <std::size_t W, std::size_t S>
const std::uint64_t* PackedStates::make_key(const std::uint64_t* bits, std::uint32_t parent, std::uint32_t op,
                                            std::uint64_t* key_out, std::uint64_t& tag) const {
  const std::uint64_t* key = bits;
  if (W != 0 ? S != 0 : symmetries_ != nullptr) {
    if (size_ != 0 && symmetries_->keeps_signatures(op)) {
      symmetries_->canonicalize_from<W>(bits, sigs_[parent], key_out);
    } else if (size_ != 0 && symmetries_->steps_one(op)) {
      if (gathered_of_ != parent) {  // once per expanded state
        gathered_ = symmetries_->gather(data_[parent]);
        gathered_of_ = parent;
      }
      symmetries_->canonicalize_step<W>(bits, gathered_, sigs_[parent], op, key_out);
    } else {
      symmetries_->canonicalize(bits, key_out);
    }
    key = key_out;
  }
  tag = hash_words<W, S>(key) & 0xffffffff00000000ULL;
  return key;
}

template <std::size_t W, std::size_t S>
std::pair<std::uint32_t, bool> PackedStates::place(const std::uint64_t* bits, const std::uint64_t* key,
                                                   std::uint64_t tag, std::uint32_t parent, std::uint32_t op) {
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = static_cast<std::size_t>(tag >> (64 - log_capacity_));
  for (;; i = (i + 1) & mask) {
    const std::uint64_t slot = slots_[i];
    if (slot == 0) break;
    if ((slot & 0xffffffff00000000ULL) == tag) {
      const auto id = static_cast<std::uint32_t>(slot) - 1;
      if (same_key<W, S>(id, key)) return {id, false};
    }
  }
  // New: stored, and the table grows past 5/8 full.
  const auto id = static_cast<std::uint32_t>(size_++);
  const std::size_t words = W != 0 ? W : words_;
  std::uint64_t* stored = data_.push_back();
  for (std::size_t w = 0; w < words; ++w) stored[w] = bits[w];
  if (W != 0 ? S != 0 : symmetries_ != nullptr) {
    const std::size_t sig_words = W != 0 ? S : sig_words_;
    std::uint64_t* sig = sigs_.push_back();
    for (std::size_t w = 0; w < sig_words; ++w) sig[w] = key[words + w];
  }
  std::uint32_t* link = links_.push_back();
  link[0] = parent;
  link[1] = op;
  slots_[i] = tag | (std::uint64_t{id} + 1);
  if (size_ * 8 > slots_.size() * 5) grow();
  return {id, true};
}

std::pair<std::uint32_t, bool> PackedStates::insert(std::uint32_t parent, std::uint32_t op) {
  std::uint64_t tag = 0;
  const std::uint64_t* key = make_key<0, 0>(scratch_.data(), parent, op, key_scratch_.data(), tag);
  return place<0, 0>(scratch_.data(), key, tag, parent, op);
}

void PackedStates::begin_batch(std::size_t n) {
  if (batch_tags_.size() < n) {
    batch_bits_.resize(n * words_);
    batch_keys_.resize(n * key_words_);
    batch_tags_.resize(n);
  }
}

template <std::size_t W, std::size_t S>
void PackedStates::stage_fixed(std::size_t k, std::uint32_t parent, std::uint32_t op) {
  std::uint64_t tag = 0;
  const std::size_t kw = W != 0 ? W + S : key_words_;
  make_key<W, S>(batch_bits_.data() + k * (W != 0 ? W : words_), parent, op, batch_keys_.data() + k * kw, tag);
  batch_tags_[k] = tag;
  __builtin_prefetch(slots_.data() + (tag >> (64 - log_capacity_)));
}

void PackedStates::fetch_staged(std::size_t k) const {
  const std::uint64_t tag = batch_tags_[k];
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = static_cast<std::size_t>(tag >> (64 - log_capacity_));; i = (i + 1) & mask) {
    const std::uint64_t slot = slots_[i];
    if (slot == 0) return;
    if ((slot & 0xffffffff00000000ULL) == tag) {
      __builtin_prefetch(data_[static_cast<std::uint32_t>(slot) - 1]);
      return;
    }
  }
}

template <std::size_t W, std::size_t S>
std::pair<std::uint32_t, bool> PackedStates::insert_staged_fixed(std::size_t k, std::uint32_t parent,
                                                                 std::uint32_t op) {
  const bool keyed = W != 0 ? S != 0 : symmetries_ != nullptr;
  const std::size_t kw = W != 0 ? W + S : key_words_;
  const std::uint64_t* bits = batch_bits_.data() + k * (W != 0 ? W : words_);
  const std::uint64_t* key = keyed ? batch_keys_.data() + k * kw : bits;
  return place<W, S>(bits, key, batch_tags_[k], parent, op);
}

void PackedStates::stage(std::size_t k, std::uint32_t parent, std::uint32_t op) { stage_fixed<0, 0>(k, parent, op); }

std::pair<std::uint32_t, bool> PackedStates::insert_staged(std::size_t k, std::uint32_t parent, std::uint32_t op) {
  return insert_staged_fixed<0, 0>(k, parent, op);
}

std::vector<Transition> PackedStates::path(std::uint32_t id, const GroundedTask& g) const {
  std::vector<Transition> plan;
  for (std::uint32_t s = id; s != 0; s = parent(s)) {
    const Operator& o = g.operators()[op(s)];
    plan.push_back(Transition{o.action, o.values});
  }
  std::reverse(plan.begin(), plan.end());
  return plan;
}

// ---------------------------------------------------------------- grounded BFS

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
    : SearchAlgorithm(task, limits), g_(grounded), states_(grounded.words(), symmetries), perimeter_depth_(perimeter) {}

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

// ---------------------------------------------------------------- best-first

GroundedBestFirstSearch::GroundedBestFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                                                 Kind kind, std::unique_ptr<Heuristic> h,
                                                 const ObjectSymmetries* symmetries)
    : SearchAlgorithm(task, limits), gt_(grounded), kind_(kind), states_(grounded.words(), symmetries) {
  hs_.push_back(std::move(h));
}

void GroundedBestFirstSearch::push(Queue& q, std::uint32_t id, std::uint32_t g, int h) {
  int key = kind_ == Kind::kAStar ? static_cast<int>(g) + weight_ * h : h;
  q.push(Entry{key, h, g, id});
}

SearchStatus GroundedBestFirstSearch::step() {
  if (kind_ == Kind::kGreedy) return greedy_step();
  Heuristic& h0 = *hs_[0];
  if (!started_) {
    started_ = true;
    hs_.resize(1);
    queues_.resize(1);
    std::vector<std::uint64_t> init = start_.empty() ? gt_.pack(task_.initial) : start_;
    std::copy(init.begin(), init.end(), states_.scratch());
    states_.insert(0, 0);
    stats_.states = 1;
    if (!gt_.goal_reachable()) return SearchStatus::kUnsolvable;
    for (auto& h : hs_) {
      if (h->path_dependent()) h->on_initial(0, states_.bits(0));
    }
    int h = h0.compute_for(0, states_.bits(0));
    ++stats_.evaluated;
    if (h == Heuristic::kInfinity) return SearchStatus::kUnsolvable;
    stats_.best_h = h;
    g_of_.push_back(0);
    closed_.push_back(0);
    h_of_.push_back(h);
    push(queues_[0], 0, 0, h);
  }
  Queue& q = queues_[0];
  if (q.empty()) return SearchStatus::kUnsolvable;
  Entry e = q.top();
  q.pop();
  if (closed_[e.id] || e.g != g_of_[e.id]) return SearchStatus::kInProgress;  // stale entry
  closed_[e.id] = 1;
  if (gt_.is_goal(states_.bits(e.id))) {
    plan_ = states_.path(e.id, gt_);
    return SearchStatus::kSolved;
  }
  ++stats_.expanded;
  gt_.applicable_operators(states_.bits(e.id), applicable_);
  const std::vector<std::uint32_t> ops = applicable_;
  for (std::uint32_t o : ops) {
    ++stats_.generated;
    gt_.apply(o, states_.bits(e.id), states_.scratch());
    const std::uint32_t g = e.g + 1;
    if (g >= bound_) continue;
    auto [sid, fresh] = states_.insert(e.id, o);
    if (fresh) {
      g_of_.push_back(g);
      closed_.push_back(0);
      h_of_.push_back(-1);
    }
    if (!fresh) {
      // A shorter path, to an open state or (LM-cut being admissible but not
      // consistent) to a closed one, which is reopened as Fast Downward's A*
      // does: the plans stay optimal.
      if (g < g_of_[sid]) {
        g_of_[sid] = g;
        closed_[sid] = 0;
        states_.set_parent(sid, e.id, o);
        int h = h_of_[sid];  // h depends on the state alone: computed once
        if (h < 0) {
          h = h0.compute_for(sid, states_.bits(sid));
          ++stats_.evaluated;
          h_of_[sid] = h;
        }
        if (h != Heuristic::kInfinity) push(queues_[0], sid, g, h);
      }
      continue;
    }
    ++stats_.states;
    int h = h0.compute_child(e.id, o, sid, states_.bits(sid));
    ++stats_.evaluated;
    h_of_[sid] = h;
    if (h == Heuristic::kInfinity || (h0.admissible() && g + static_cast<std::uint32_t>(h) >= bound_)) {
      h0.forget(sid);  // a dead end, even relaxed, or it cannot beat the bound: never expanded
      continue;
    }
    if (stats_.best_h < 0 || h < stats_.best_h) stats_.best_h = h;
    push(queues_[0], sid, g, h);
  }
  h0.forget(e.id);  // its children have their h
  return SearchStatus::kInProgress;
}

// Greedy best-first search evaluates lazily, as LAMA does: a state's h values
// (and preferred operators) are computed when it is expanded, and its
// successors wait in the open lists under their parent's values, as (parent,
// operator) pairs: a successor becomes a state only when it is taken from a
// list, so that only expanded states are stored (on 100 blocks, a state is
// 1.3 KB and an expansion has ~20 successors). A goal is still seen when it
// is generated.
void GroundedBestFirstSearch::push_successor(Queue& q, std::uint32_t parent, std::uint32_t op, std::uint32_t g, int h) {
  q.push(Entry{h, h, g, parent, op});
}

std::size_t GroundedBestFirstSearch::memory_bytes() const {
  std::size_t b = states_.bytes() + g_of_.capacity() * 12;
  for (const auto& h : hs_) b += h->bytes();
  for (const Queue& q : queues_) b += q.size() * sizeof(Entry);
  return b;
}

SearchStatus GroundedBestFirstSearch::greedy_step() {
  std::uint32_t id = 0, g = 0;
  if (!started_) {
    started_ = true;
    queues_.resize(2 * hs_.size());
    priority_.assign(queues_.size(), 0);
    best_.assign(hs_.size(), Heuristic::kInfinity);
    h_values_.resize(hs_.size());
    std::vector<std::uint64_t> init = start_.empty() ? gt_.pack(task_.initial) : start_;
    std::copy(init.begin(), init.end(), states_.scratch());
    states_.insert(0, 0);
    stats_.states = 1;
    if (!gt_.goal_reachable()) return SearchStatus::kUnsolvable;
    if (gt_.is_goal(states_.bits(0))) return SearchStatus::kSolved;
    for (auto& h : hs_) {
      if (h->path_dependent()) h->on_initial(0, states_.bits(0));
    }
  } else {
    // Alternate between the lists as Fast Downward does: take from the one
    // with the lowest priority counter; progress boosts the preferred lists.
    std::size_t qi = queues_.size();
    for (std::size_t i = 0; i < queues_.size(); ++i) {
      if (!queues_[i].empty() && (qi == queues_.size() || priority_[i] < priority_[qi])) qi = i;
    }
    if (qi == queues_.size()) return SearchStatus::kUnsolvable;
    ++priority_[qi];
    const Entry e = queues_[qi].top();
    queues_[qi].pop();
    gt_.apply(e.op, states_.bits(e.id), states_.scratch());
    auto [sid, fresh] = states_.insert(e.id, e.op);
    if (!fresh) return SearchStatus::kInProgress;  // reached before: expanded, or a dead end
    ++stats_.states;
    id = sid;
    g = e.g;
    for (auto& h : hs_) {
      if (h->path_dependent()) h->on_reach(e.id, id, true, states_.bits(id));
    }
  }
  const std::uint64_t* bits = states_.bits(id);
  bool progress = false;
  preferred_.clear();
  for (std::size_t i = 0; i < hs_.size(); ++i) {
    const int h = hs_[i]->compute_for(id, bits);
    hs_[i]->forget(id);  // nothing of it is asked for again (lazy search evaluates each state once)
    ++stats_.evaluated;
    if (h == Heuristic::kInfinity) {  // a dead end, even relaxed
      if (id == 0) return SearchStatus::kUnsolvable;
      return SearchStatus::kInProgress;
    }
    h_values_[i] = h;
    if (h < best_[i]) {
      progress = progress || best_[i] != Heuristic::kInfinity;
      best_[i] = h;
    }
    preferred_.insert(preferred_.end(), hs_[i]->preferred().begin(), hs_[i]->preferred().end());
  }
  if (progress) {
    for (std::size_t i = 1; i < queues_.size(); i += 2) priority_[i] -= kBoost;  // trust the preferred operators
  }
  stats_.best_h = best_[0];
  std::sort(preferred_.begin(), preferred_.end());
  ++stats_.expanded;
  if (g + 1 >= bound_) return SearchStatus::kInProgress;  // no successor can beat the bound
  gt_.applicable_operators(bits, applicable_);
  for (std::uint32_t o : applicable_) {
    ++stats_.generated;
    gt_.apply(o, states_.bits(id), states_.scratch());
    if (gt_.is_goal(states_.scratch())) {
      const std::uint32_t sid = states_.insert(id, o).first;
      ++stats_.states;
      plan_ = states_.path(sid, gt_);
      return SearchStatus::kSolved;
    }
    const bool is_preferred = std::binary_search(preferred_.begin(), preferred_.end(), o);
    for (std::size_t i = 0; i < hs_.size(); ++i) {
      push_successor(queues_[2 * i], id, o, g + 1, h_values_[i]);
      if (is_preferred) push_successor(queues_[2 * i + 1], id, o, g + 1, h_values_[i]);
    }
  }
  return SearchStatus::kInProgress;
}

// ---------------------------------------------------------------- hill-climbing

GroundedHillClimbing::GroundedHillClimbing(const Task& task, GroundedTask& grounded, SearchLimits limits,
                                           std::unique_ptr<Heuristic> h, std::unique_ptr<SearchAlgorithm> fallback,
                                           const ObjectSymmetries* symmetries)
    : SearchAlgorithm(task, limits),
      gt_(grounded),
      h_(std::move(h)),
      symmetries_(symmetries),
      fallback_(std::move(fallback)) {}

std::size_t GroundedHillClimbing::memory_bytes() const {
  if (falling_back_) return fallback_->memory();
  std::size_t b = phase_ ? phase_->bytes() : 0;
  for (const auto& v : helpful_) b += v.capacity() * sizeof(std::uint32_t) + sizeof(v);
  return b;
}

void GroundedHillClimbing::set_agenda(std::vector<std::vector<std::uint32_t>> agenda) {
  Agenda a;
  a.landmarks.resize(agenda.size());
  a.goals = std::move(agenda);
  set_agenda(std::move(a));
}

void GroundedHillClimbing::set_agenda(Agenda agenda) {
  agenda_.clear();
  agenda_landmarks_.clear();
  pending_.clear();
  if (agenda.goals.size() <= 1) return;
  std::vector<std::uint32_t> first = agenda.goals[0];
  first.insert(first.end(), agenda.landmarks[0].begin(), agenda.landmarks[0].end());
  if (!h_->set_goal(first)) return;
  agenda_ = std::move(agenda.goals);
  agenda_landmarks_ = std::move(agenda.landmarks);
  entry_ = 0;
  subgoal_ = agenda_[0];
  pending_ = agenda_landmarks_[0];
}

bool GroundedHillClimbing::at_current_goal(const std::uint64_t* bits) {
  if (!pending_.empty()) return false;
  if (agenda_.empty() || entry_ + 1 == agenda_.size()) return gt_.is_goal(bits);
  return std::all_of(subgoal_.begin(), subgoal_.end(),
                     [&](std::uint32_t f) { return GroundedTask::holds(bits, f); });
}

void GroundedHillClimbing::note_reached(std::uint32_t sid) {
  reached_.resize(gt_.words(), 0);
  for (std::uint32_t s = sid;; s = phase_->parent(s)) {
    const std::uint64_t* b = phase_->bits(s);
    for (std::size_t w = 0; w < reached_.size(); ++w) reached_[w] |= b[w];
    if (s == 0) break;
  }
}

bool GroundedHillClimbing::reaches_pending(const std::uint64_t* bits) const {
  return std::any_of(pending_.begin(), pending_.end(), [&](std::uint32_t f) { return GroundedTask::holds(bits, f); });
}

void GroundedHillClimbing::aim() {
  std::vector<std::uint32_t> goal = subgoal_;
  goal.insert(goal.end(), pending_.begin(), pending_.end());
  h_->set_goal(goal);
}

bool GroundedHillClimbing::advance_agenda(const std::uint64_t* bits) {
  auto holds = [&](std::uint32_t f) { return GroundedTask::holds(bits, f); };
  if (reaches_pending(bits)) {  // reached once: no longer aimed at
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(), holds), pending_.end());
    aim();
  }
  while (at_current_goal(bits)) {
    if (agenda_.empty() || entry_ + 1 == agenda_.size()) return true;
    ++entry_;
    subgoal_.insert(subgoal_.end(), agenda_[entry_].begin(), agenda_[entry_].end());
    pending_ = agenda_landmarks_[entry_];  // less those reached on the way here
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                  [&](std::uint32_t f) { return holds(f) || GroundedTask::holds(reached_.data(), f); }),
                   pending_.end());
    aim();
  }
  return false;
}

void GroundedHillClimbing::start_phase(const std::uint64_t* root) {
  std::vector<std::uint64_t> copy(root, root + gt_.words());
  phase_ = std::make_unique<PackedStates>(gt_.words(), symmetries_);
  std::copy(copy.begin(), copy.end(), phase_->scratch());
  phase_->insert(0, 0);
  helpful_.assign(1, h_->preferred());
  phase_h_.assign(1, best_h_);
  plateau_ = {};
  on_plateau_ = false;
  plateau_expanded_ = 0;
  next_ = 0;
}

SearchStatus GroundedHillClimbing::step() {
  if (falling_back_) {
    SearchStatus s = fallback_->advance();
    combine_statistics(before_fallback_, fallback_->statistics());
    if (s == SearchStatus::kSolved) plan_ = fallback_->plan();
    return s;
  }
  auto fall_back = [&]() {
    falling_back_ = true;
    before_fallback_ = stats_;
    plan_.clear();
    phase_.reset();
    helpful_.clear();
    return SearchStatus::kInProgress;
  };
  if (!started_) {
    started_ = true;
    std::vector<std::uint64_t> init = gt_.pack(task_.initial);
    if (!gt_.goal_reachable()) return SearchStatus::kUnsolvable;
    reached_ = init;
    if (advance_agenda(init.data())) return SearchStatus::kSolved;
    best_h_ = h_->compute(init.data());
    if (best_h_ == Heuristic::kInfinity) return SearchStatus::kUnsolvable;
    stats_.best_h = best_h_;
    stats_.states = 1;
    start_phase(init.data());
  }
  if (next_ > kPhaseBudget && !on_plateau_) {  // a wide plateau: best-first from here
    on_plateau_ = true;
    plateau_started_ = stats_.seconds;
    for (std::size_t i = next_; i < phase_->size(); ++i) {
      if (phase_h_[i] != Heuristic::kInfinity) plateau_.emplace(phase_h_[i], static_cast<std::uint32_t>(i));
    }
  }
  if (on_plateau_ ? plateau_expanded_ > kPlateauBudget || plateau_.empty() ||
                        stats_.seconds - plateau_started_ > limits_.seconds * 2 / 3
                  : next_ > kPhaseBudget) {
    return fall_back();
  }
  if (!on_plateau_ && next_ >= phase_->size()) {
    if (all_operators_) return fall_back();  // stuck: no better state reachable from here
    all_operators_ = true;                   // retry the phase with every operator
    std::vector<std::uint64_t> root(phase_->bits(0), phase_->bits(0) + gt_.words());
    h_->compute(root.data());
    start_phase(root.data());
  }
  std::uint32_t id = 0;
  if (on_plateau_) {
    id = plateau_.top().second;
    plateau_.pop();
    ++plateau_expanded_;
  } else {
    id = static_cast<std::uint32_t>(next_++);
  }
  ++stats_.expanded;
  gt_.applicable_operators(phase_->bits(id), applicable_);
  std::vector<std::uint32_t> ops;
  if (all_operators_) {
    ops = applicable_;
  } else {
    std::vector<std::uint32_t> helpful = helpful_[id];
    std::sort(helpful.begin(), helpful.end());
    for (std::uint32_t o : applicable_) {
      if (std::binary_search(helpful.begin(), helpful.end(), o)) ops.push_back(o);
    }
  }
  for (std::uint32_t o : ops) {
    ++stats_.generated;
    gt_.apply(o, phase_->bits(id), phase_->scratch());
    auto [sid, fresh] = phase_->insert(id, o);
    if (!fresh) continue;
    ++stats_.states;
    const std::uint64_t* bits = phase_->bits(sid);
    const bool goal = reaches_pending(bits) || at_current_goal(bits);  // the aim, or a step of it
    int h = goal ? 0 : h_->compute(bits);
    helpful_.push_back(h_->preferred());
    phase_h_.push_back(h);
    if (h == Heuristic::kInfinity) continue;
    if (on_plateau_) plateau_.emplace(h, sid);
    if (goal || h < best_h_) {  // better: the path joins the plan and a new phase starts here
      std::vector<Transition> path = phase_->path(sid, gt_);
      plan_.insert(plan_.end(), path.begin(), path.end());
      note_reached(sid);
      if (goal) {
        if (advance_agenda(bits)) return SearchStatus::kSolved;
        h = h_->compute(bits);  // towards the agenda's next entry
        if (h == Heuristic::kInfinity) return fall_back();
      }
      best_h_ = h;
      stats_.best_h = h;
      all_operators_ = false;
      std::vector<std::uint64_t> root(bits, bits + gt_.words());
      start_phase(root.data());
      return SearchStatus::kInProgress;
    }
  }
  return SearchStatus::kInProgress;
}

// ---------------------------------------------------------------- anytime

AnytimeSearch::AnytimeSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                             std::unique_ptr<SearchAlgorithm> first, HeuristicMaker make_h,
                             const ObjectSymmetries* symmetries, std::vector<int> weights)
    : SearchAlgorithm(task, limits),
      gt_(grounded),
      current_(std::move(first)),
      make_h_(std::move(make_h)),
      symmetries_(symmetries),
      weights_(std::move(weights)) {}

SearchStatus AnytimeSearch::step() {
  if (!current_) return plan_.empty() ? SearchStatus::kUnsolvable : SearchStatus::kSolved;
  SearchStatus s = current_->advance();
  combine_statistics(done_, current_->statistics());
  if (s == SearchStatus::kInProgress) return s;
  done_.expanded = stats_.expanded;
  done_.generated = stats_.generated;
  done_.states = stats_.states;
  if (s == SearchStatus::kSolved && (plan_.empty() || current_->plan().size() < plan_.size())) {
    plan_ = shorten_plan(gt_, task_, current_->plan());  // a tighter bound for the next search
    ++improvements_;
    if (on_plan_) on_plan_(plan_, stats_);
  } else if (plan_.empty()) {
    return s;  // no first plan: as the first search says
  }
  current_.reset();
  if (next_weight_ >= weights_.size() || plan_.size() <= 1) return SearchStatus::kSolved;
  auto next = std::make_unique<GroundedBestFirstSearch>(task_, gt_, limits_, GroundedBestFirstSearch::Kind::kAStar,
                                                        make_h_(), symmetries_);
  next->set_weight(weights_[next_weight_++]);
  next->set_bound(static_cast<std::uint32_t>(plan_.size()));
  current_ = std::move(next);
  return SearchStatus::kInProgress;
}

// ---------------------------------------------------------------- paper

PaperSearch::PaperSearch(const Task& task, LiftedSuccessorGenerator& gen, SearchLimits limits)
    : SearchAlgorithm(task, limits), lifted_(gen) {
  // The root node: the knowledge base with only its facts visible (the
  // actions' and the goal's own atoms hidden, so that no query matches them).
  base_ = AtomSpace::make_frame(task.kb);
  std::vector<char> keep(task.kb->table().size(), 0);
  auto mark = [&](auto&& self, Handle h) -> void {
    if (keep[h.id]) return;
    keep[h.id] = 1;
    for (Handle o : task.kb->outgoing(h)) self(self, o);
  };
  for (Handle f : task.static_facts) mark(mark, f);
  for (Handle f : task.initial) mark(mark, f);
  std::vector<Handle> all = task.kb->atoms();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (!keep[it->id]) base_->remove(*it, true);
  }
  nodes_.push_back(Node{-1, -1, 0, 0, static_cast<std::uint32_t>(task.initial.size())});
  fluents_ = task.initial;
}

std::size_t PaperSearch::memory_bytes() const {
  return nodes_.capacity() * sizeof(Node) + (values_.capacity() + fluents_.capacity()) * sizeof(Handle);
}

void PaperSearch::apply_with_parameters(AtomSpace& frame, const Action& a, const std::vector<Handle>& values) {
  // "With parameters": the query runs with its variables bound in advance...
  query::Grounding g;
  bool found = false;
  query::GroundingSink sink = [&](const query::Grounding& x) {
    g = x;
    found = true;
    return false;
  };
  query::match(frame, a.pattern, values, sink);
  if (!found) return;
  // ... and its rewrite terms are instantiated in the node's own space.
  for (Handle rw : a.rewrites) query::instantiate(frame, a.pattern, g, rw);
}

std::shared_ptr<AtomSpace> PaperSearch::frame_of(std::size_t node) {
  // Rebuilt along the branch (a chain of child spaces, one per action), so
  // that stored nodes need not keep their spaces.
  std::vector<std::size_t> branch;
  for (auto n = static_cast<std::int32_t>(node); n > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    branch.push_back(static_cast<std::size_t>(n));
  }
  std::shared_ptr<AtomSpace> frame = base_;
  for (auto it = branch.rbegin(); it != branch.rend(); ++it) {
    const Node& nd = nodes_[*it];
    const Action& a = task_.actions[static_cast<std::size_t>(nd.action)];
    std::vector<Handle> values(values_.begin() + nd.values_begin,
                               values_.begin() + nd.values_begin + static_cast<long>(a.pattern.variables().size()));
    auto child = AtomSpace::make_frame(frame);
    apply_with_parameters(*child, a, values);
    frame = child;
  }
  return frame;
}

bool PaperSearch::repeats_branch(const State& s, std::int32_t parent) const {
  for (std::int32_t n = parent; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    const Node& nd = nodes_[static_cast<std::size_t>(n)];
    if (nd.fluents_end - nd.fluents_begin == s.size() &&
        std::equal(s.begin(), s.end(), fluents_.begin() + nd.fluents_begin)) {
      return true;
    }
  }
  return false;
}

SearchStatus PaperSearch::step() {
  if (next_ == 0 && stats_.expanded == 0 && lifted_.is_goal(task_.initial)) return SearchStatus::kSolved;
  if (next_ >= nodes_.size()) return SearchStatus::kUnsolvable;
  const std::size_t id = next_++;
  std::shared_ptr<AtomSpace> frame = frame_of(id);
  const Node node = nodes_[id];
  State fluents(fluents_.begin() + node.fluents_begin, fluents_.begin() + node.fluents_end);
  ++stats_.expanded;

  std::vector<int> allowed;
  if (node.action >= 0 && !task_.actions[static_cast<std::size_t>(node.action)].successors.empty()) {
    allowed = task_.actions[static_cast<std::size_t>(node.action)].successors;
  } else {
    for (std::size_t a = 0; a < task_.actions.size(); ++a) allowed.push_back(static_cast<int>(a));
  }
  for (int ai : allowed) {
    const Action& a = task_.actions[static_cast<std::size_t>(ai)];
    // A temporary node: the action executed "without parameters"; its
    // groundings name the objects the action applies to.
    auto temporary = AtomSpace::make_frame(frame);
    std::vector<query::Grounding> objects = query::find_groundings(*temporary, a.pattern);
    for (const query::Grounding& g : objects) {
      for (Handle rw : a.rewrites) query::instantiate(*temporary, a.pattern, g, rw);
    }
    for (const query::Grounding& g : objects) {
      ++stats_.generated;
      auto child = AtomSpace::make_frame(frame);
      apply_with_parameters(*child, a, g.values);
      State next = lifted_.apply(fluents, Transition{ai, g.values});
      if (repeats_branch(next, static_cast<std::int32_t>(id))) continue;
      nodes_.push_back(Node{static_cast<std::int32_t>(id), ai, static_cast<std::uint32_t>(values_.size()),
                            static_cast<std::uint32_t>(fluents_.size()),
                            static_cast<std::uint32_t>(fluents_.size() + next.size())});
      values_.insert(values_.end(), g.values.begin(), g.values.end());
      fluents_.insert(fluents_.end(), next.begin(), next.end());
      ++stats_.states;
      if (query::satisfiable(*child, task_.goal)) {
        for (auto n = static_cast<std::int32_t>(nodes_.size() - 1); n > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
          const Node& nd = nodes_[static_cast<std::size_t>(n)];
          const auto nv = task_.actions[static_cast<std::size_t>(nd.action)].pattern.variables().size();
          plan_.push_back(Transition{nd.action, std::vector<Handle>(values_.begin() + nd.values_begin,
                                                                    values_.begin() + nd.values_begin + static_cast<long>(nv))});
        }
        std::reverse(plan_.begin(), plan_.end());
        return SearchStatus::kSolved;
      }
    }
  }
  return SearchStatus::kInProgress;
}

}  // namespace atomplan::planner
