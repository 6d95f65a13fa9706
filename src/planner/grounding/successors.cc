// The grounded engine's successors: the applicability index, the operators'
// bit masks, packed states and the goal test (grounded_task.h).
#include <algorithm>

#include <absl/container/inlined_vector.h>

#include "planner/grounding/grounded_task.h"

namespace atomplan::planner {

// The achievers of each fact, and the applicability index: each operator
// under its precondition fact that fewest operators need.
void GroundedTask::build_index() {
  achievers_.assign(facts_.size(), {});
  for (std::uint32_t o = 0; o < ops_.size(); ++o) {
    for (std::uint32_t f : ops_[o].add) achievers_[f].push_back(o);
    for (const CondEffect& e : ops_[o].cond) {
      for (std::uint32_t f : e.add) {
        if (achievers_[f].empty() || achievers_[f].back() != o) achievers_[f].push_back(o);
      }
    }
  }

  // The applicability index.
  std::vector<std::uint32_t> uses(facts_.size(), 0);
  for (const Operator& op : ops_) {
    for (std::uint32_t f : op.pre) ++uses[f];
  }
  std::vector<std::uint32_t> key_of(ops_.size(), 0);
  key_begin_.assign(facts_.size() + 1, 0);
  for (std::size_t o = 0; o < ops_.size(); ++o) {
    const auto& pre = ops_[o].pre;
    if (pre.empty()) {
      keyless_.push_back(static_cast<std::uint32_t>(o));
      continue;
    }
    key_of[o] = *std::min_element(pre.begin(), pre.end(), [&](std::uint32_t a, std::uint32_t b) {
      return uses[a] < uses[b];
    });
    ++key_begin_[key_of[o] + 1];
  }
  for (std::size_t f = 0; f < facts_.size(); ++f) key_begin_[f + 1] += key_begin_[f];
  key_ops_.resize(key_begin_.back());
  {
    std::vector<std::uint32_t> fill(key_begin_.begin(), key_begin_.end() - 1);
    for (std::size_t o = 0; o < ops_.size(); ++o) {
      if (!ops_[o].pre.empty()) key_ops_[fill[key_of[o]]++] = static_cast<std::uint32_t>(o);
    }
  }
}

std::vector<std::uint64_t> GroundedTask::pack(const State& s) const {
  std::vector<std::uint64_t> bits(words_, 0);
  for (Handle h : s) {
    auto it = fact_id_.find(h);
    if (it != fact_id_.end()) bits[it->second / 64] |= std::uint64_t{1} << (it->second % 64);
  }
  return bits;
}

State GroundedTask::unpack(const std::uint64_t* bits) const {
  State s;
  for (std::uint32_t f = 0; f < facts_.size(); ++f) {
    if (holds(bits, f)) s.push_back(facts_[f]);
  }
  return s;  // facts_ is in handle order, so s is sorted
}

bool GroundedTask::applicable(const Operator& op, const std::uint64_t* bits) const {
  for (std::uint32_t f : op.pre) {
    if (!holds(bits, f)) return false;
  }
  for (std::uint32_t f : op.neg) {
    if (holds(bits, f)) return false;
  }
  return true;
}

void GroundedTask::applicable_operators(const std::uint64_t* bits, std::vector<std::uint32_t>& out) const {
  out.clear();
  for (std::uint32_t o : keyless_) {
    if (applicable(o, bits)) out.push_back(o);
  }
  for (std::size_t w = 0; w < words_; ++w) {
    for (std::uint64_t word = bits[w]; word != 0; word &= word - 1) {
      const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(word));
      for (std::uint32_t i = key_begin_[f], end = key_begin_[f + 1]; i != end; ++i) {
        if (applicable(key_ops_[i], bits)) out.push_back(key_ops_[i]);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

template <std::size_t W>
void GroundedTask::applicable_operators_fixed(const std::uint64_t* bits, std::vector<std::uint32_t>& out) const {
  out.clear();
  for (std::uint32_t o : keyless_) {
    if (applicable_fixed<W>(o, bits)) out.push_back(o);
  }
  for (std::size_t w = 0; w < W; ++w) {
    for (std::uint64_t word = bits[w] & keys_[w]; word != 0; word &= word - 1) {
      const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(word));
      for (std::uint32_t i = key_begin_[f], end = key_begin_[f + 1]; i != end; ++i) {
        if (applicable_fixed<W>(key_ops_[i], bits)) out.push_back(key_ops_[i]);
      }
    }
  }
  // In operator order: an insertion sort, as they are few.
  for (std::size_t i = 1; i < out.size(); ++i) {
    const std::uint32_t o = out[i];
    std::size_t j = i;
    for (; j > 0 && out[j - 1] > o; --j) out[j] = out[j - 1];
    out[j] = o;
  }
}

template void GroundedTask::applicable_operators_fixed<1>(const std::uint64_t*, std::vector<std::uint32_t>&) const;
template void GroundedTask::applicable_operators_fixed<2>(const std::uint64_t*, std::vector<std::uint32_t>&) const;
template void GroundedTask::applicable_operators_fixed<3>(const std::uint64_t*, std::vector<std::uint32_t>&) const;
template void GroundedTask::applicable_operators_fixed<4>(const std::uint64_t*, std::vector<std::uint32_t>&) const;

void GroundedTask::build_masks() {
  auto add = [](std::vector<WordMask>& masks, std::size_t from, std::uint32_t f, bool second) {
    const auto word = static_cast<std::uint32_t>(f / 64);
    auto it = std::find_if(masks.begin() + static_cast<std::ptrdiff_t>(from), masks.end(),
                           [&](const WordMask& m) { return m.word == word; });
    if (it == masks.end()) it = masks.insert(masks.end(), WordMask{0, 0, word});
    (second ? it->b : it->a) |= std::uint64_t{1} << (f % 64);
  };
  pre_begin_.assign(1, 0);
  eff_begin_.assign(1, 0);
  for (const Operator& op : ops_) {
    const std::size_t p = pre_masks_.size(), e = eff_masks_.size();
    for (std::uint32_t f : op.pre) add(pre_masks_, p, f, false);
    for (std::uint32_t f : op.neg) add(pre_masks_, p, f, true);
    for (std::uint32_t f : op.add) add(eff_masks_, e, f, false);
    for (std::uint32_t f : op.del) add(eff_masks_, e, f, true);
    pre_begin_.push_back(static_cast<std::uint32_t>(pre_masks_.size()));
    eff_begin_.push_back(static_cast<std::uint32_t>(eff_masks_.size()));
  }
  keys_.assign(words_, 0);
  for (std::size_t f = 0; f + 1 < key_begin_.size(); ++f) {
    if (key_begin_[f + 1] != key_begin_[f]) keys_[f / 64] |= std::uint64_t{1} << (f % 64);
  }
  if (words_ > kDenseWords) return;
  const std::size_t w = words_;
  dense_.assign(ops_.size() * 4 * w, 0);
  for (std::size_t o = 0; o < ops_.size(); ++o) {
    std::uint64_t* m = dense_.data() + o * 4 * w;
    auto set = [&](std::size_t row, std::uint32_t f) { m[row * w + f / 64] |= std::uint64_t{1} << (f % 64); };
    for (std::uint32_t f : ops_[o].pre) set(0, f);
    for (std::uint32_t f : ops_[o].neg) set(1, f);
    for (std::uint32_t f : ops_[o].add) set(2, f);
    for (std::uint32_t f : ops_[o].del) set(3, f);
  }
}

void GroundedTask::apply(const Operator& op, const std::uint64_t* bits, std::uint64_t* out) const {
  for (std::size_t i = 0; i < words_; ++i) out[i] = bits[i];
  for (std::uint32_t f : op.del) out[f / 64] &= ~(std::uint64_t{1} << (f % 64));
  for (std::uint32_t f : op.add) out[f / 64] |= std::uint64_t{1} << (f % 64);
  apply_conditional(op, bits, out);
}

void GroundedTask::apply_conditional(const Operator& op, const std::uint64_t* bits, std::uint64_t* out) const {
  if (op.cond.empty()) return;
  auto set = [&](std::uint32_t f) { out[f / 64] |= std::uint64_t{1} << (f % 64); };
  absl::InlinedVector<const CondEffect*, 8> firing;
  for (const CondEffect& e : op.cond) {
    if (std::all_of(e.pre.begin(), e.pre.end(), [&](std::uint32_t f) { return holds(bits, f); }) &&
        std::none_of(e.neg.begin(), e.neg.end(), [&](std::uint32_t f) { return holds(bits, f); })) {
      firing.push_back(&e);
      for (std::uint32_t f : e.del) out[f / 64] &= ~(std::uint64_t{1} << (f % 64));
    }
  }
  // Adds after every delete: an add wins, the step's own too.
  for (const CondEffect* e : firing) {
    for (std::uint32_t f : e->add) set(f);
  }
  if (!firing.empty()) {
    for (std::uint32_t f : op.add) set(f);
  }
}

bool GroundedTask::is_goal(const std::uint64_t* bits) {
  if (!goal_reachable_) return false;  // a goal fact no state can hold was dropped from goal_pos_
  if (goal_is_ground_) {
    for (std::uint32_t f : goal_pos_) {
      if (!holds(bits, f)) return false;
    }
    for (std::uint32_t f : goal_neg_) {
      if (holds(bits, f)) return false;
    }
    return true;
  }
  return lifted_->is_goal(unpack(bits));
}

}  // namespace atomplan::planner
