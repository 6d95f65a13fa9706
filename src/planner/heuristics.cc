#include "planner/heuristics.h"

#include <algorithm>

namespace atomplan::planner {
namespace {

class Blind : public Heuristic {
 public:
  explicit Blind(const GroundedTask& t) : t_(t) {}
  int compute(const std::uint64_t* s) override { return goal_holds(s) ? 0 : 1; }
  bool admissible() const override { return true; }

 private:
  bool goal_holds(const std::uint64_t* s) const {
    for (std::uint32_t f : t_.goal_facts()) {
      if (!((s[f / 64] >> (f % 64)) & 1U)) return false;
    }
    return true;
  }
  const GroundedTask& t_;
};

// h_max, h_add and h_FF share one relaxed exploration.
class Relaxed : public Heuristic {
 public:
  enum class Kind { kMax, kAdd, kFF };
  Relaxed(const GroundedTask& t, Kind k) : t_(t), kind_(k) {
    const auto& ops = t.operators();
    by_pre_.assign(t.num_facts(), {});
    for (std::uint32_t o = 0; o < ops.size(); ++o) {
      for (std::uint32_t f : ops[o].pre) by_pre_[f].push_back(o);
      if (ops[o].pre.empty()) no_pre_.push_back(o);
    }
    cost_.resize(t.num_facts());
    supporter_.resize(t.num_facts());
    unsat_.resize(ops.size());
    op_cost_.resize(ops.size());
  }
  bool admissible() const override { return kind_ == Kind::kMax; }

  int compute(const std::uint64_t* s) override {
    explore(s);
    preferred_.clear();
    int h = 0;
    for (std::uint32_t g : t_.goal_facts()) {
      if (cost_[g] == kInfinity) return kInfinity;
      h = kind_ == Kind::kMax ? std::max(h, cost_[g]) : h + cost_[g];
    }
    if (kind_ != Kind::kFF) return h;
    // The relaxed plan: best supporters, back from the goals.
    marked_.assign(t_.operators().size(), 0);
    seen_.assign(t_.num_facts(), 0);
    std::vector<std::uint32_t> open(t_.goal_facts().begin(), t_.goal_facts().end());
    int plan = 0;
    while (!open.empty()) {
      std::uint32_t f = open.back();
      open.pop_back();
      if (seen_[f] || cost_[f] == 0) continue;
      seen_[f] = 1;
      std::uint32_t o = supporter_[f];
      if (marked_[o]) continue;
      marked_[o] = 1;
      ++plan;
      const Operator& op = t_.operators()[o];
      open.insert(open.end(), op.pre.begin(), op.pre.end());
      if (t_.applicable(op, s)) preferred_.push_back(o);
    }
    return plan;
  }

 private:
  // A Dijkstra over facts with unit-cost operators: costs are small
  // integers, so the queue is a list of buckets.
  void explore(const std::uint64_t* s) {
    const auto& ops = t_.operators();
    std::fill(cost_.begin(), cost_.end(), kInfinity);
    for (auto& b : buckets_) b.clear();
    auto reach = [&](std::uint32_t f, int c, std::uint32_t by) {
      if (c >= cost_[f]) return;
      cost_[f] = c;
      supporter_[f] = by;
      if (static_cast<std::size_t>(c) >= buckets_.size()) buckets_.resize(static_cast<std::size_t>(c) + 1);
      buckets_[static_cast<std::size_t>(c)].push_back(f);
    };
    for (std::size_t w = 0; w < t_.words(); ++w) {
      for (std::uint64_t word = s[w]; word != 0; word &= word - 1) {
        reach(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word))), 0, 0);
      }
    }
    for (std::uint32_t o = 0; o < ops.size(); ++o) {
      unsat_[o] = static_cast<std::uint32_t>(ops[o].pre.size());
      op_cost_[o] = 0;
    }
    auto fire = [&](std::uint32_t o) {
      for (std::uint32_t a : ops[o].add) reach(a, op_cost_[o] + 1, o);
    };
    for (std::uint32_t o : no_pre_) fire(o);
    for (std::size_t c = 0; c < buckets_.size(); ++c) {
      for (std::size_t i = 0; i < buckets_[c].size(); ++i) {  // the bucket may grow while read
        std::uint32_t f = buckets_[c][i];
        if (cost_[f] != static_cast<int>(c)) continue;  // reached more cheaply since
        for (std::uint32_t o : by_pre_[f]) {
          op_cost_[o] = kind_ == Kind::kMax ? std::max(op_cost_[o], static_cast<int>(c)) : op_cost_[o] + static_cast<int>(c);
          if (--unsat_[o] == 0) fire(o);
        }
      }
    }
  }

  const GroundedTask& t_;
  Kind kind_;
  std::vector<std::vector<std::uint32_t>> by_pre_;
  std::vector<std::uint32_t> no_pre_;
  std::vector<int> cost_, op_cost_;
  std::vector<std::uint32_t> supporter_, unsat_;
  std::vector<char> marked_, seen_;
  std::vector<std::vector<std::uint32_t>> buckets_;
};

}  // namespace

const std::vector<HeuristicInfo>& heuristic_registry() {
  static const std::vector<HeuristicInfo> r = {
      {"blind", "0 at the goal, 1 elsewhere", true},
      {"hmax", "the costliest goal fact under the delete relaxation (admissible)", true},
      {"hadd", "the sum of the goal facts' relaxed costs", false},
      {"hff", "the length of a relaxed plan (FF's heuristic), with preferred operators", false},
  };
  return r;
}

Result<std::unique_ptr<Heuristic>> make_heuristic(const std::string& name, const GroundedTask& task) {
  if (!task.goal_is_ground() && name != "blind") {
    return Error{"heuristic " + name + " needs a goal without variables"};
  }
  if (name == "blind") return std::unique_ptr<Heuristic>(std::make_unique<Blind>(task));
  if (name == "hmax") return std::unique_ptr<Heuristic>(std::make_unique<Relaxed>(task, Relaxed::Kind::kMax));
  if (name == "hadd") return std::unique_ptr<Heuristic>(std::make_unique<Relaxed>(task, Relaxed::Kind::kAdd));
  if (name == "hff") return std::unique_ptr<Heuristic>(std::make_unique<Relaxed>(task, Relaxed::Kind::kFF));
  return Error{"unknown heuristic '" + name + "'"};
}

}  // namespace atomplan::planner
