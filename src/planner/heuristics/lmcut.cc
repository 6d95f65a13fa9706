#include "planner/heuristics/lmcut.h"
#include "planner/heuristics/registry.h"

#include <algorithm>
#include <limits>
#include <memory>

#include <absl/container/flat_hash_map.h>

#include "planner/heuristics/flat_operators.h"
#include "util/monotone_queue.h"

namespace atomplan::planner {
namespace {

// LM-cut (Helmert & Domshlak 2009): repeatedly computes h_max, takes the
// cut of operators that cross from the facts reachable without the "goal
// zone" into it (in the justification graph of h_max's precondition choices),
// adds the cut's cheapest cost to h and subtracts it from the cut's costs.
// Every cut is a disjunctive action landmark, so the sum is admissible.
// After a cut, h_max is updated incrementally (values only fall). The
// operators' lists are flattened into arrays for locality; marks are
// generation stamps, so nothing is cleared between rounds.
class LmCut : public Heuristic {
 public:
  LmCut(const GroundedTask& t, CostType type) : t_(t), ops_(t), base_cost_(t.costs(type)) {
    const std::size_t nf = t.num_facts();
    const std::size_t nops = ops_.size();
    value_.resize(nf);
    zone_.assign(nf, 0);
    reached_.assign(nf, 0);
    cost_.resize(nops);
    unsat_.resize(nops);
    pcf_.resize(nops);
    stack_.resize(nf + 1);
    cut_.resize(nops + 1);
    pre_count_.resize(nops);
    for (std::size_t o = 0; o < nops; ++o) pre_count_[o] = ops_.pre_begin[o + 1] - ops_.pre_begin[o];
    chosen_head_.resize(nf);
    chosen_next_.resize(nops);
    chosen_prev_.resize(nops);
    const int most = base_cost_.empty() ? 0 : *std::max_element(base_cost_.begin(), base_cost_.end());
    can_keep_ = nops <= std::numeric_limits<std::uint16_t>::max() && most <= std::numeric_limits<std::uint16_t>::max();
  }
  bool admissible() const override { return true; }

  int compute(const std::uint64_t* s) override {
    std::copy(base_cost_.begin(), base_cost_.end(), cost_.begin());
    return cut_rounds_impl(s, 0, nullptr);
  }

  // A search's state: its landmarks are kept for its children.
  int compute_for(std::uint32_t id, const std::uint64_t* s) override {
    std::copy(base_cost_.begin(), base_cost_.end(), cost_.begin());
    if (!can_keep_) return cut_rounds_impl(s, 0, nullptr);
    record_.clear();
    const int h = cut_rounds_impl(s, 0, &record_);
    keep(id);
    return h;
  }

  // Incremental LM-cut (Pommerening & Helmert, ICAPS 2013): every landmark
  // of the parent that does not hold `op` is a landmark of the child (a plan
  // from the child, after op, is one from the parent), so the child starts
  // with those and their costs taken off their operators, and cuts only
  // what is left: a cost partitioning, admissible, and far fewer rounds.
  int compute_child(std::uint32_t parent, std::uint32_t op, std::uint32_t child, const std::uint64_t* s) override {
    auto found = can_keep_ ? kept_.find(parent) : kept_.end();
    if (found == kept_.end()) return compute_for(child, s);
    const Ref from = found->second;
    const std::uint16_t* in = at(from);
    record_.clear();
    std::copy(base_cost_.begin(), base_cost_.end(), cost_.begin());
    int h = 0;
    for (std::size_t i = 0; i < from.size;) {
      const int m = in[i];
      const std::size_t n = in[i + 1];
      const std::uint16_t* ops = in + i + 2;
      if (std::find(ops, ops + n, op) == ops + n) {
        h += m;
        for (std::size_t k = 0; k < n; ++k) cost_[ops[k]] -= m;
        record_.insert(record_.end(), in + i, in + i + 2 + n);
      }
      i += 2 + n;
    }
    h = cut_rounds_impl(s, h, &record_);
    keep(child);
    return h;
  }

  void forget(std::uint32_t id) override {
    auto it = kept_.find(id);
    if (it == kept_.end()) return;
    release(it->second);
    kept_.erase(it);
  }
  std::size_t bytes() const override {
    return block_bytes_ + kept_.capacity() * (sizeof(std::pair<std::uint32_t, Ref>) + 1);
  }

 private:
  // A state's landmarks: (cost, size, operators...)*, in 16 bits (so only
  // for tasks of up to 65,535 operators, each costing at most 65,535; a
  // landmark's cost is at most its operators').
  using Landmarks = std::vector<std::uint16_t>;

  // The kept records live in blocks of kBlock entries (a record is never
  // split; a longer one gets a block of its own), and a block is freed when
  // its last record is forgotten: a search's end frees a few thousand
  // blocks, not a small vector a state (millions of them took rovers p14's
  // A* 0.9 s past its time limit).
  struct Ref {
    std::uint32_t block, offset, size;
  };
  static constexpr std::size_t kBlock = std::size_t{1} << 16;
  const std::uint16_t* at(const Ref& r) const { return r.size == 0 ? nullptr : blocks_[r.block].data.get() + r.offset; }
  // record_ becomes state id's record (replacing the one it had).
  void keep(std::uint32_t id) {
    const Ref r = store(record_);
    auto [it, fresh] = kept_.try_emplace(id, r);
    if (!fresh) {
      release(it->second);
      it->second = r;
    }
  }
  Ref store(const Landmarks& rec) {
    if (rec.empty()) return Ref{0, 0, 0};
    const auto n = static_cast<std::uint32_t>(rec.size());
    if (!has_current_ || blocks_[current_].used + n > blocks_[current_].capacity) {
      const std::size_t capacity = std::max<std::size_t>(kBlock, n);
      std::uint32_t b;
      if (!free_.empty()) {
        b = free_.back();
        free_.pop_back();
      } else {
        b = static_cast<std::uint32_t>(blocks_.size());
        blocks_.emplace_back();
      }
      blocks_[b].data = std::make_unique<std::uint16_t[]>(capacity);
      blocks_[b].capacity = static_cast<std::uint32_t>(capacity);
      blocks_[b].used = 0;
      blocks_[b].live = 0;
      block_bytes_ += capacity * sizeof(std::uint16_t);
      current_ = b;
      has_current_ = true;
    }
    Block& blk = blocks_[current_];
    std::copy(rec.begin(), rec.end(), blk.data.get() + blk.used);
    const Ref r{current_, blk.used, n};
    blk.used += n;
    ++blk.live;
    return r;
  }
  void release(const Ref& r) {
    if (r.size == 0) return;
    if (--blocks_[r.block].live == 0) free_block(r.block);
  }
  void free_block(std::uint32_t b) {
    block_bytes_ -= std::size_t{blocks_[b].capacity} * sizeof(std::uint16_t);
    blocks_[b].data.reset();
    blocks_[b].capacity = blocks_[b].used = 0;
    free_.push_back(b);
    if (has_current_ && b == current_) has_current_ = false;
  }

  // LM-cut's rounds from the costs in cost_ and h found so far; each cut is
  // appended to `record` (when given).
  int cut_rounds_impl(const std::uint64_t* s, int h, Landmarks* record) {
    explore(s);
    // Each fact's list of the operators that chose it as their precondition:
    // the forward pass follows those alone, not every operator the fact is a
    // precondition of.
    std::fill(chosen_head_.begin(), chosen_head_.end(), kNone);
    for (std::uint32_t o = 0; o < pcf_.size(); ++o) {
      if (pcf_[o] != kNone) link_chosen(o, pcf_[o]);
    }
    // Local pointers: the compiler cannot tell that the stack's writes leave
    // the member arrays alone, and would reload them in every loop.
    const std::uint32_t* pcf = pcf_.data();
    const std::uint32_t* unsat = unsat_.data();
    const int* cost = cost_.data();
    const int* value = value_.data();
    const std::uint32_t* by_add_begin = ops_.by_add_begin.data();
    const std::uint32_t* by_add = ops_.by_add.data();
    const std::uint32_t* add_begin = ops_.add_begin.data();
    const std::uint32_t* add = ops_.add.data();
    std::uint32_t* zone = zone_.data();
    std::uint32_t* reached = reached_.data();
    std::uint32_t* stack = stack_.data();  // each fact is pushed at most once a round
    const std::size_t words = t_.words();
    for (;;) {
      std::uint32_t top = 0;
      int gmax = -1;
      for (std::uint32_t g : t_.goal_facts()) {
        if (value[g] == kInfinity) return kInfinity;
        if (value[g] > gmax) gmax = value[g], top = g;
      }
      if (gmax <= 0) return h;
      const std::uint32_t stamp = ++stamp_;
      // The goal zone: back from the costliest goal through zero-cost
      // operators' precondition choices.
      std::size_t sp = 0;
      stack[sp++] = top;
      zone[top] = stamp;
      while (sp != 0) {
        const std::uint32_t f = stack[--sp];
        for (std::uint32_t i = by_add_begin[f], end = by_add_begin[f + 1]; i < end; ++i) {
          const std::uint32_t o = by_add[i];
          if (cost[o] != 0 || unsat[o] != 0 || pcf[o] == kNone) continue;
          const std::uint32_t p = pcf[o];
          if (zone[p] != stamp) zone[p] = stamp, stack[sp++] = p;
        }
      }
      // Forward from the state without entering the zone; the operators that
      // would enter it are the cut.
      std::size_t cuts = 0;
      std::uint32_t* cut = cut_.data();
      for (std::size_t w = 0; w < words; ++w) {
        for (std::uint64_t word = s[w]; word != 0; word &= word - 1) {
          auto f = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word)));
          reached[f] = stamp;
          stack[sp++] = f;
        }
      }
      auto follow = [&](std::uint32_t o) {
        bool in_cut = false;
        for (std::uint32_t i = add_begin[o], end = add_begin[o + 1]; i < end; ++i) {
          const std::uint32_t e = add[i];
          if (zone[e] == stamp) {
            in_cut = true;
          } else if (reached[e] != stamp) {
            reached[e] = stamp;
            stack[sp++] = e;
          }
        }
        if (in_cut) cut[cuts++] = o;
      };
      for (std::uint32_t o : ops_.no_pre) follow(o);
      const std::uint32_t* chosen_head = chosen_head_.data();
      const std::uint32_t* chosen_next = chosen_next_.data();
      while (sp != 0) {
        const std::uint32_t f = stack[--sp];
        for (std::uint32_t o = chosen_head[f]; o != kNone; o = chosen_next[o]) follow(o);
      }
      if (cuts == 0) return h;  // cannot happen with a finite h_max; be safe
      int m = kInfinity;
      for (std::size_t i = 0; i < cuts; ++i) m = std::min(m, cost_[cut[i]]);
      h += m;
      if (record != nullptr) {
        record->push_back(static_cast<std::uint16_t>(m));
        record->push_back(static_cast<std::uint16_t>(cuts));
        for (std::size_t i = 0; i < cuts; ++i) record->push_back(static_cast<std::uint16_t>(cut[i]));
      }
      for (std::size_t i = 0; i < cuts; ++i) cost_[cut[i]] -= m;
      cut_count_ = cuts;
      update_after_cut();
    }
  }

  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  static int sum(int a, int b) { return a >= kInfinity - b ? kInfinity - 1 : a + b; }

  void push(std::uint32_t f, int c) {
    value_[f] = c;
    queue_.push(c, f);
  }

  // The lists of operators by chosen precondition (intrusive, doubly linked).
  void link_chosen(std::uint32_t o, std::uint32_t f) {
    chosen_prev_[o] = kNone;
    chosen_next_[o] = chosen_head_[f];
    if (chosen_head_[f] != kNone) chosen_prev_[chosen_head_[f]] = o;
    chosen_head_[f] = o;
  }
  void unlink_chosen(std::uint32_t o, std::uint32_t f) {
    if (chosen_prev_[o] != kNone) {
      chosen_next_[chosen_prev_[o]] = chosen_next_[o];
    } else {
      chosen_head_[f] = chosen_next_[o];
    }
    if (chosen_next_[o] != kNone) chosen_prev_[chosen_next_[o]] = chosen_prev_[o];
  }

  // h_max under cost_, with each reached operator's precondition choice
  // (its costliest precondition; kNone for none).
  void explore(const std::uint64_t* s) {
    std::fill(value_.begin(), value_.end(), kInfinity);
    queue_.clear();
    for (std::size_t w = 0; w < t_.words(); ++w) {
      for (std::uint64_t word = s[w]; word != 0; word &= word - 1) {
        push(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word))), 0);
      }
    }
    std::copy(pre_count_.begin(), pre_count_.end(), unsat_.begin());
    std::fill(pcf_.begin(), pcf_.end(), kNone);
    // Local pointers (see compute()).
    int* value = value_.data();
    const int* cost = cost_.data();
    std::uint32_t* unsat = unsat_.data();
    std::uint32_t* pcf = pcf_.data();
    const std::uint32_t* by_pre_begin = ops_.by_pre_begin.data();
    const std::uint32_t* by_pre = ops_.by_pre.data();
    const std::uint32_t* add_begin = ops_.add_begin.data();
    const std::uint32_t* add = ops_.add.data();
    auto fire = [&](std::uint32_t o, int at) {
      const int c = sum(at, cost[o]);
      for (std::uint32_t i = add_begin[o], end = add_begin[o + 1]; i < end; ++i) {
        if (c < value[add[i]]) push(add[i], c);
      }
    };
    for (std::uint32_t o : ops_.no_pre) fire(o, 0);
    int c = 0;
    std::uint32_t f = 0;
    while (queue_.pop(c, f)) {
      if (value[f] != c) continue;
      for (std::uint32_t j = by_pre_begin[f], end = by_pre_begin[f + 1]; j < end; ++j) {
        const std::uint32_t o = by_pre[j];
        if (--unsat[o] == 0) {
          pcf[o] = f;  // the last precondition reached is a costliest one
          fire(o, c);
        }
      }
    }
  }

  // After the cut's costs fell: h_max values can only fall, so the decreases
  // are propagated from the cut's effects in increasing order (as Fast
  // Downward does), and an operator's precondition choice is recomputed
  // when its chosen precondition fell.
  void update_after_cut() {
    queue_.clear();
    int* value = value_.data();
    const int* cost = cost_.data();
    const std::uint32_t* unsat = unsat_.data();
    std::uint32_t* pcf = pcf_.data();
    const std::uint32_t* by_pre_begin = ops_.by_pre_begin.data();
    const std::uint32_t* by_pre = ops_.by_pre.data();
    const std::uint32_t* pre_begin = ops_.pre_begin.data();
    const std::uint32_t* pre = ops_.pre.data();
    const std::uint32_t* add_begin = ops_.add_begin.data();
    const std::uint32_t* add = ops_.add.data();
    auto lower = [&](std::uint32_t o, int base) {
      const int c = sum(base, cost[o]);
      for (std::uint32_t i = add_begin[o], end = add_begin[o + 1]; i < end; ++i) {
        if (c < value[add[i]]) push(add[i], c);
      }
    };
    for (std::size_t i = 0; i < cut_count_; ++i) {
      const std::uint32_t o = cut_[i];
      lower(o, pcf[o] == kNone ? 0 : value[pcf[o]]);
    }
    int c = 0;
    std::uint32_t f = 0;
    while (queue_.pop(c, f)) {
      if (value[f] != c) continue;
      for (std::uint32_t j = by_pre_begin[f], end = by_pre_begin[f + 1]; j < end; ++j) {
        const std::uint32_t o = by_pre[j];
        if (unsat[o] != 0 || pcf[o] != f) continue;
        int best = -1;
        std::uint32_t arg = f;
        for (std::uint32_t k = pre_begin[o], kend = pre_begin[o + 1]; k < kend; ++k) {
          if (value[pre[k]] > best) best = value[pre[k]], arg = pre[k];
        }
        if (arg != f) {
          unlink_chosen(o, f);
          link_chosen(o, arg);
        }
        pcf[o] = arg;
        lower(o, best);
      }
    }
  }

  const GroundedTask& t_;
  FlatOperators ops_;
  std::vector<int> base_cost_;  // the operators' costs under the heuristic's cost type
  std::vector<int> value_, cost_;
  std::vector<std::uint32_t> unsat_, pcf_, stack_, cut_, zone_, reached_, pre_count_;
  std::vector<std::uint32_t> chosen_head_, chosen_next_, chosen_prev_;  // operators by pcf_
  std::size_t cut_count_ = 0;  // cut_'s first cut_count_ entries are the last cut
  bool can_keep_ = false;  // whether operators fit in 16 bits
  absl::flat_hash_map<std::uint32_t, Ref> kept_;  // per search state: its landmarks, until forgotten
  struct Block {
    std::unique_ptr<std::uint16_t[]> data;
    std::uint32_t capacity = 0, used = 0, live = 0;
  };
  std::vector<Block> blocks_;
  std::vector<std::uint32_t> free_;  // indices of freed blocks
  std::uint32_t current_ = 0;        // the block records go into, if has_current_
  bool has_current_ = false;
  std::size_t block_bytes_ = 0;
  Landmarks record_;  // the record being made
  std::uint32_t stamp_ = 0;
  MonotoneQueue queue_;
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcut(const GroundedTask& task, CostType type) {
  return std::make_unique<LmCut>(task, type);
}

HeuristicEntry lmcut_heuristic() {
  return {{.name = "lmcut",
           .description = "LM-cut: a sum of disjunctive action landmarks from h_max cuts (admissible, much stronger "
                          "than hmax); in A*, a state starts from its parent's landmarks",
           .properties = {.admissible = true,
                          .needs_ground_goal = true,
                          .needs_grounding = true,
                          .conditional_effects = false}},
          [](const GroundedTask& t, CostType c) { return make_lmcut(t, c); }};
}

}  // namespace atomplan::planner
