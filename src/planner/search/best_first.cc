#include "planner/search/best_first.h"
#include "planner/search/registry.h"

#include <algorithm>
#include <limits>

namespace atomplan::planner {

namespace {

// g + c, at most just below UINT32_MAX (a bound of UINT32_MAX prunes nothing).
std::uint32_t add_cost(std::uint32_t g, int c) {
  const std::uint64_t sum = std::uint64_t{g} + static_cast<std::uint64_t>(c);
  return sum >= std::numeric_limits<std::uint32_t>::max() - 1 ? std::numeric_limits<std::uint32_t>::max() - 1
                                                             : static_cast<std::uint32_t>(sum);
}

}  // namespace

BestFirstSearch::BestFirstSearch(const Task& task, std::unique_ptr<StateSpace> space, SearchLimits limits, Kind kind,
                                 std::unique_ptr<Heuristic> h)
    : SearchAlgorithm(task, limits), space_(std::move(space)), kind_(kind) {
  hs_.push_back(std::move(h));
}

BestFirstSearch::BestFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits, Kind kind,
                                 std::unique_ptr<Heuristic> h, const ObjectSymmetries* symmetries)
    : BestFirstSearch(task, std::make_unique<GroundedSpace>(task, grounded, symmetries), limits, kind, std::move(h)) {}

void BestFirstSearch::push(Queue& q, std::uint32_t id, std::uint32_t g, int h) {
  const long long f = static_cast<long long>(g) + static_cast<long long>(weight_) * h;
  const int key = kind_ == Kind::kAStar ? static_cast<int>(std::min<long long>(f, Heuristic::kInfinity - 1)) : h;
  q.push(Entry{key, h, g, id});
}

SearchStatus BestFirstSearch::step() {
  if (kind_ == Kind::kGreedy) return greedy_step();
  Heuristic& h0 = *hs_[0];
  if (!started_) {
    started_ = true;
    hs_.resize(1);
    queues_.resize(1);
    space_->start();
    stats_.states = 1;
    if (!space_->goal_reachable()) return SearchStatus::kUnsolvable;
    for (auto& h : hs_) {
      if (h->path_dependent()) h->on_initial(0, space_->facts(0));
    }
    int h = h0.compute_for(0, space_->facts(0));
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
  if (space_->is_goal(e.id)) {
    plan_ = space_->path(e.id);
    return SearchStatus::kSolved;
  }
  ++stats_.expanded;
  space_->applicable(e.id, applicable_);
  const std::vector<std::uint32_t> ops = applicable_;
  for (std::uint32_t o : ops) {
    ++stats_.generated;
    const std::uint32_t g = add_cost(e.g, space_->cost(o, cost_type_));
    if (g >= bound_) continue;
    space_->generate(e.id, o);
    auto [sid, fresh] = space_->insert_pending(e.id, o);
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
        space_->set_parent(sid, e.id, o);
        int h = h_of_[sid];  // h depends on the state alone: computed once
        if (h < 0) {
          h = h0.compute_for(sid, space_->facts(sid));
          ++stats_.evaluated;
          h_of_[sid] = h;
        }
        if (h != Heuristic::kInfinity) push(queues_[0], sid, g, h);
      }
      continue;
    }
    ++stats_.states;
    int h = h0.compute_child(e.id, o, sid, space_->facts(sid));
    ++stats_.evaluated;
    h_of_[sid] = h;
    if (h == Heuristic::kInfinity || (h0.admissible() && std::uint64_t{g} + static_cast<std::uint64_t>(h) >= bound_)) {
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
void BestFirstSearch::push_successor(GreedyList& q, std::uint32_t parent, std::uint32_t op, std::uint32_t g, int h) {
  q.push(Entry{h, h, g, parent, op});
}

void BestFirstSearch::GreedyList::push(const Entry& e) {
  ++size_;
  if (e.key >= kBuckets || e.key < 0) {
    beyond_.push(e);
    return;
  }
  const auto k = static_cast<std::size_t>(e.key);
  if (k >= buckets_.size()) buckets_.resize(k + 1);
  buckets_[k].push(Slot{e.id, e.op});
  least_ = std::min(least_, k);
}

BestFirstSearch::Entry BestFirstSearch::GreedyList::pop() {
  --size_;
  while (least_ < buckets_.size() && buckets_[least_].empty()) ++least_;
  if (least_ == buckets_.size()) {
    Entry e = beyond_.top();
    beyond_.pop();
    return e;
  }
  const Slot slot = buckets_[least_].pop();
  const int h = static_cast<int>(least_);
  return Entry{h, h, 0, slot.id, slot.op};
}

std::size_t BestFirstSearch::GreedyList::bytes() const {
  return (size_ - beyond_.size()) * sizeof(Slot) + beyond_.size() * sizeof(Entry);
}

std::uint64_t BestFirstSearch::TypeList::next_random() {
  rng_ ^= rng_ << 13;  // xorshift64
  rng_ ^= rng_ >> 7;
  rng_ ^= rng_ << 17;
  return rng_;
}

void BestFirstSearch::TypeList::push(const Entry& e) {
  const std::uint64_t type = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(e.h)) << 32) | e.g;
  auto [it, fresh] = bucket_of_.try_emplace(type, static_cast<std::uint32_t>(buckets_.size()));
  if (fresh) {
    buckets_.emplace_back();
    types_.push_back(type);
  }
  buckets_[it->second].push_back(e);
  ++size_;
}

BestFirstSearch::Entry BestFirstSearch::TypeList::pop() {
  const std::size_t b = next_random() % buckets_.size();
  std::vector<Entry>& bucket = buckets_[b];
  const std::size_t k = next_random() % bucket.size();
  const Entry e = bucket[k];
  bucket[k] = bucket.back();
  bucket.pop_back();
  --size_;
  if (bucket.empty()) {  // the last bucket takes its place
    bucket_of_.erase(types_[b]);
    if (b + 1 != buckets_.size()) {
      buckets_[b] = std::move(buckets_.back());
      types_[b] = types_.back();
      bucket_of_[types_[b]] = static_cast<std::uint32_t>(b);
    }
    buckets_.pop_back();
    types_.pop_back();
  }
  return e;
}

std::size_t BestFirstSearch::memory_bytes() const {
  std::size_t b = space_->bytes() + g_of_.capacity() * 12;
  for (const auto& h : hs_) b += h->bytes();
  for (const Queue& q : queues_) b += q.size() * sizeof(Entry);
  for (const GreedyList& q : lists_) b += q.bytes();
  b += g_expanded_.capacity() * sizeof(std::uint32_t);
  b += types_.size() * sizeof(Entry);
  return b;
}

SearchStatus BestFirstSearch::greedy_step() {
  std::uint32_t id = 0, g = 0;
  if (!started_) {
    started_ = true;
    lists_.resize(2 * hs_.size());
    priority_.assign(lists_.size() + (type_based_ ? 1 : 0), 0);
    best_.assign(hs_.size(), Heuristic::kInfinity);
    h_values_.resize(hs_.size());
    space_->start();
    stats_.states = 1;
    if (!space_->goal_reachable()) return SearchStatus::kUnsolvable;
    if (space_->is_goal(0)) return SearchStatus::kSolved;
    for (auto& h : hs_) {
      if (h->path_dependent()) h->on_initial(0, space_->facts(0));
    }
  } else {
    // Alternate between the lists as Fast Downward does: take from the one
    // with the lowest priority counter; progress boosts the preferred lists.
    const std::size_t none = priority_.size();
    std::size_t qi = none;
    for (std::size_t i = 0; i < priority_.size(); ++i) {
      const bool empty = i < lists_.size() ? lists_[i].empty() : types_.empty();
      if (!empty && (qi == none || priority_[i] < priority_[qi])) qi = i;
    }
    if (qi == none) return SearchStatus::kUnsolvable;
    ++priority_[qi];
    const Entry e = qi < lists_.size() ? lists_[qi].pop() : types_.pop();
    space_->generate(e.id, e.op);
    auto [sid, fresh] = space_->insert_pending(e.id, e.op);
    if (!fresh) return SearchStatus::kInProgress;  // reached before: expanded, or a dead end
    ++stats_.states;
    id = sid;
    g = add_cost(g_expanded_[e.id], space_->cost(e.op, cost_type_));  // what was pushed as the successor's g
    for (auto& h : hs_) {
      if (h->path_dependent()) h->on_reach(e.id, id, true, space_->facts(id));
    }
  }
  const std::uint64_t* bits = space_->facts(id);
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
    for (std::size_t i = 1; i < lists_.size(); i += 2) priority_[i] -= kBoost;  // trust the preferred operators
  }
  stats_.best_h = best_[0];
  std::sort(preferred_.begin(), preferred_.end());
  ++stats_.expanded;
  if (id >= g_expanded_.size()) g_expanded_.resize(std::max<std::size_t>(id + 1, g_expanded_.size() * 2), 0);
  g_expanded_[id] = g;
  space_->applicable(id, applicable_);
  for (std::uint32_t o : applicable_) {
    const std::uint32_t gs = add_cost(g, space_->cost(o, cost_type_));
    if (gs >= bound_) continue;  // it cannot beat the bound
    ++stats_.generated;
    space_->generate(id, o);
    if (space_->pending_is_goal()) {
      const std::uint32_t sid = space_->insert_pending(id, o).first;
      ++stats_.states;
      plan_ = space_->path(sid);
      return SearchStatus::kSolved;
    }
    const bool is_preferred = std::binary_search(preferred_.begin(), preferred_.end(), o);
    for (std::size_t i = 0; i < hs_.size(); ++i) {
      push_successor(lists_[2 * i], id, o, gs, h_values_[i]);
      if (is_preferred) push_successor(lists_[2 * i + 1], id, o, gs, h_values_[i]);
    }
    if (type_based_) types_.push(Entry{h_values_[0], h_values_[0], gs, id, o});
  }
  return SearchStatus::kInProgress;
}

namespace {
Result<std::unique_ptr<SearchAlgorithm>> make_best_first(const SearchSpec& spec, const SearchContext& c,
                                                         BestFirstSearch::Kind kind) {
  auto hs = c.heuristics(spec);
  if (!hs) return hs.error();
  auto search = std::make_unique<BestFirstSearch>(c.task, c.space(), c.limits, kind, std::move(hs.value()[0]));
  search->set_cost_type(c.resolve(spec.cost));
  if (kind == BestFirstSearch::Kind::kGreedy) search->set_type_based(spec.types.value_or(false));
  for (std::size_t i = 1; i < hs.value().size(); ++i) search->add_heuristic(std::move(hs.value()[i]));
  return std::unique_ptr<SearchAlgorithm>(std::move(search));
}
}  // namespace

SearchEntry astar_search() {
  return {{.name = "astar",
           .syntax = "astar(H())",
           .description = "A*: cheapest plans (shortest without action costs), with an admissible H (blind, hmax, "
                          "lmcut)",
           .properties = {.takes_heuristic = true, .optimal = true, .needs_admissible = true}},
          [](const SearchSpec& s, const SearchContext& c) { return make_best_first(s, c, BestFirstSearch::Kind::kAStar); }};
}

SearchEntry gbfs_search() {
  return {{.name = "gbfs",
           .syntax = "gbfs(H())",
           .description = "greedy best-first, lazy evaluation, preferred operators boosted on progress (as LAMA's "
                          "first search)",
           .properties = {.takes_heuristic = true,
                          .several_heuristics = true,
                          .path_dependent_heuristics = true,
                          .type_based_option = true}},
          [](const SearchSpec& s, const SearchContext& c) { return make_best_first(s, c, BestFirstSearch::Kind::kGreedy); }};
}

}  // namespace atomplan::planner
