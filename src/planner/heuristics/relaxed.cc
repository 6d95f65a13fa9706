#include "planner/heuristics/relaxed.h"
#include "planner/heuristics/registry.h"

#include <algorithm>
#include <limits>

#include "planner/heuristics/flat_operators.h"
#include "util/monotone_queue.h"

namespace atomplan::planner {
namespace {

// h_max, h_add and h_FF share one relaxed exploration: a Dijkstra over facts
// (a list of buckets for unit costs; else MonotoneQueue: buckets for small
// costs, a heap for large ones) that stops
// once every goal is settled; an operator's cost is taken from its
// preconditions when the last is reached, plus its own cost (under the
// heuristic's cost type). h_FF extracts a relaxed plan from the best
// supporters, back from the goals; its value is the plan's cost.
class Relaxed : public Heuristic {
 public:
  enum class Kind { kMax, kAdd, kFF };
  Relaxed(const GroundedTask& t, Kind k, CostType type) : t_(t), kind_(k), ops_(t) {
    const std::vector<int> costs = t.costs(type);
    for (std::uint32_t p : ops_.parent) op_cost_.push_back(costs[p]);  // a conditional effect costs its step
    unit_ = std::all_of(op_cost_.begin(), op_cost_.end(), [](int c) { return c == 1; });
    cost_.resize(t.num_facts());
    supporter_.resize(t.num_facts());
    seen_.assign(t.num_facts(), 0);
    marked_.assign(ops_.size(), 0);
    unsat_init_.resize(ops_.size());
    for (std::uint32_t o = 0; o < ops_.size(); ++o) unsat_init_[o] = ops_.pre_begin[o + 1] - ops_.pre_begin[o];
    set_goal(t.goal_facts());
  }
  bool admissible() const override { return kind_ == Kind::kMax; }
  bool set_goal(const std::vector<std::uint32_t>& facts) override {
    goal_ = facts;
    is_goal_.assign(t_.num_facts(), 0);
    goals_ = 0;
    for (std::uint32_t g : goal_) goals_ += is_goal_[g] ? 0 : 1, is_goal_[g] = 1;
    return true;
  }

  int compute(const std::uint64_t* s) override {
    explore(s);
    preferred_.clear();
    long long h = 0;
    for (std::uint32_t g : goal_) {
      if (cost_[g] == kInfinity) return kInfinity;
      h = kind_ == Kind::kMax ? std::max<long long>(h, cost_[g]) : h + cost_[g];
    }
    if (kind_ != Kind::kFF) return clamp(h);
    const std::uint32_t stamp = ++stamp_;
    std::vector<std::uint32_t>& open = open_;
    open.assign(goal_.begin(), goal_.end());
    long long plan = 0;
    while (!open.empty()) {
      std::uint32_t f = open.back();
      open.pop_back();
      if (seen_[f] == stamp || supporter_[f] == kInitial) continue;
      seen_[f] = stamp;
      std::uint32_t o = supporter_[f];
      if (marked_[o] == stamp) continue;
      marked_[o] = stamp;
      plan += op_cost_[o];
      open.insert(open.end(), ops_.pre.begin() + ops_.pre_begin[o], ops_.pre.begin() + ops_.pre_begin[o + 1]);
      if (t_.applicable(ops_.parent[o], s)) preferred_.push_back(ops_.parent[o]);
    }
    if (ops_.size() > t_.operators().size()) {  // a step's effects may each have been used
      std::sort(preferred_.begin(), preferred_.end());
      preferred_.erase(std::unique(preferred_.begin(), preferred_.end()), preferred_.end());
    }
    return clamp(plan);
  }

 private:
  static constexpr std::uint32_t kInitial = std::numeric_limits<std::uint32_t>::max();  // true in the state
  static int clamp(long long v) { return v >= kInfinity ? kInfinity - 1 : static_cast<int>(v); }

  void explore(const std::uint64_t* s) {
    std::fill(cost_.begin(), cost_.end(), kInfinity);
    unsat_.assign(unsat_init_.begin(), unsat_init_.end());
    if (unit_) {
      for (auto& b : buckets_) b.clear();
    } else {
      queue_.clear();
    }
    std::size_t goals_left = goals_;
    // Local pointers: the queue's writes would make the compiler reload
    // the member arrays in every loop.
    int* cost = cost_.data();
    std::uint32_t* supporter = supporter_.data();
    std::uint32_t* unsat = unsat_.data();
    const int* op_cost = op_cost_.data();
    const char* is_goal = is_goal_.data();
    const std::uint32_t* pre_begin = ops_.pre_begin.data();
    const std::uint32_t* pre = ops_.pre.data();
    const std::uint32_t* add_begin = ops_.add_begin.data();
    const std::uint32_t* add = ops_.add.data();
    const std::uint32_t* by_pre_begin = ops_.by_pre_begin.data();
    const std::uint32_t* by_pre = ops_.by_pre.data();
    const bool max = kind_ == Kind::kMax;
    auto reach = [&](std::uint32_t f, int c, std::uint32_t by) {
      if (c >= cost[f]) return;
      cost[f] = c;
      supporter[f] = by;
      if (!unit_) {
        queue_.push(c, f);
        return;
      }
      if (static_cast<std::size_t>(c) >= buckets_.size()) buckets_.resize(static_cast<std::size_t>(c) + 1);
      buckets_[static_cast<std::size_t>(c)].push_back(f);
    };
    for (std::size_t w = 0; w < t_.words(); ++w) {
      for (std::uint64_t word = s[w]; word != 0; word &= word - 1) {
        reach(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word))), 0, kInitial);
      }
    }
    auto fire = [&](std::uint32_t o) {
      long long c = 0;
      for (std::uint32_t i = pre_begin[o], end = pre_begin[o + 1]; i < end; ++i) {
        const int p = cost[pre[i]];
        c = max ? std::max<long long>(c, p) : c + p;
      }
      const int at = clamp(c + op_cost[o]);
      for (std::uint32_t i = add_begin[o], end = add_begin[o + 1]; i < end; ++i) reach(add[i], at, o);
    };
    for (std::uint32_t o : ops_.no_pre) fire(o);
    auto settle = [&](std::uint32_t f) {
      for (std::uint32_t j = by_pre_begin[f], end = by_pre_begin[f + 1]; j < end; ++j) {
        const std::uint32_t o = by_pre[j];
        if (--unsat[o] == 0) fire(o);
      }
    };
    if (unit_) {
      // Unit costs: the buckets read in place (the hot loop of the blocks
      // world, a fifth faster than through the queue's pop()).
      for (std::size_t c = 0; c < buckets_.size() && goals_left > 0; ++c) {
        for (std::size_t i = 0; i < buckets_[c].size(); ++i) {  // the bucket may grow while read
          const std::uint32_t f = buckets_[c][i];
          if (cost[f] != static_cast<int>(c)) continue;  // reached more cheaply since
          if (is_goal[f] && --goals_left == 0) break;    // every goal settled: the rest cannot matter
          settle(f);
        }
      }
      return;
    }
    int c = 0;
    std::uint32_t f = 0;
    while (goals_left > 0 && queue_.pop(c, f)) {
      if (cost[f] != c) continue;                  // reached more cheaply since
      if (is_goal[f] && --goals_left == 0) break;  // every goal settled: the rest cannot matter
      settle(f);
    }
  }

  const GroundedTask& t_;
  Kind kind_;
  FlatOperators ops_;
  std::vector<int> op_cost_;
  std::vector<int> cost_;
  std::vector<std::uint32_t> supporter_, unsat_, unsat_init_, seen_, marked_, open_;
  std::vector<std::uint32_t> goal_;
  std::vector<char> is_goal_;
  std::size_t goals_ = 0;  // distinct goal facts
  std::uint32_t stamp_ = 0;
  bool unit_ = true;  // every operator costs 1: buckets_, else queue_
  std::vector<std::vector<std::uint32_t>> buckets_;
  MonotoneQueue queue_;
};

}  // namespace

std::unique_ptr<Heuristic> make_relaxed(const GroundedTask& task, RelaxedKind kind, CostType type) {
  switch (kind) {
    case RelaxedKind::kMax: return std::make_unique<Relaxed>(task, Relaxed::Kind::kMax, type);
    case RelaxedKind::kAdd: return std::make_unique<Relaxed>(task, Relaxed::Kind::kAdd, type);
    case RelaxedKind::kFF: break;
  }
  return std::make_unique<Relaxed>(task, Relaxed::Kind::kFF, type);
}

HeuristicEntry hmax_heuristic() {
  return {{.name = "hmax",
           .description = "the costliest goal fact under the delete relaxation (admissible)",
           .properties = {.admissible = true, .needs_ground_goal = true, .needs_grounding = true}},
          [](const GroundedTask& t, CostType c) { return make_relaxed(t, RelaxedKind::kMax, c); }};
}

HeuristicEntry hadd_heuristic() {
  return {{.name = "hadd",
           .description = "the sum of the goal facts' relaxed costs",
           .properties = {.needs_ground_goal = true, .needs_grounding = true}},
          [](const GroundedTask& t, CostType c) { return make_relaxed(t, RelaxedKind::kAdd, c); }};
}

HeuristicEntry hff_heuristic() {
  return {{.name = "hff",
           .description = "the cost of a relaxed plan (FF's heuristic), with preferred operators",
           .properties = {.needs_ground_goal = true, .needs_grounding = true}},
          [](const GroundedTask& t, CostType c) { return make_relaxed(t, RelaxedKind::kFF, c); }};
}

}  // namespace atomplan::planner
