#include "planner/analysis/perimeter.h"

#include <algorithm>
#include <limits>

#include <absl/container/flat_hash_set.h>

#include "util/bits.h"

namespace atomplan::planner {

GoalPerimeter GoalPerimeter::start(const GroundedTask& g, FactMutexes mutexes) {
  GoalPerimeter p;
  const std::size_t w = g.words();
  p.words_ = w;
  if (!g.goal_is_ground()) return p;
  p.g_ = &g;
  p.mutexes_ = std::move(mutexes);
  const std::vector<Operator>& ops = g.operators();
  p.deleters_.assign(g.num_facts(), {});
  for (std::uint32_t o = 0; o < ops.size(); ++o) {
    for (std::uint32_t f : ops[o].del) p.deleters_[f].push_back(o);
  }
  std::vector<std::uint64_t> goal(2 * w, 0);
  for (std::uint32_t f : g.goal_facts()) set_bit(goal.data(), f);
  for (std::uint32_t f : g.goal_negative_facts()) set_bit(goal.data() + w, f);
  p.level_begin_.push_back(0);
  p.masks_ = goal;
  p.dist_.push_back(0);
  p.op_.push_back(0);
  p.next_.push_back(0);
  p.known_.insert(goal);
  p.count_.assign(g.num_facts(), 0);
  std::vector<std::uint8_t> decided(g.num_facts(), 0);
  std::uint32_t only = 0;
  p.roots_.push_back(p.build_node(&only, &only + 1, decided));
  return p;
}

GoalPerimeter GoalPerimeter::build(const GroundedTask& g, unsigned depth, std::size_t max_members,
                                   FactMutexes mutexes) {
  GoalPerimeter p = start(g, std::move(mutexes));
  while (p.depth() < depth && p.deepen(max_members)) continue;
  return p;
}

bool GoalPerimeter::add(const std::vector<std::uint64_t>& next, std::uint32_t from, std::uint32_t o) {
  if (mutexes_.computed() && !mutexes_.consistent(next.data())) return false;
  if (!known_.insert(next).second) return false;
  masks_.insert(masks_.end(), next.begin(), next.end());
  dist_.push_back(static_cast<std::uint8_t>(depth_ + 1));
  op_.push_back(o);
  next_.push_back(from);
  return true;
}

bool GoalPerimeter::deepen(std::size_t max_members, const StopFlag* stop) {
  if (!can_deepen() || depth_ == 255) return false;
  const std::size_t w = words_;
  const std::vector<Operator>& ops = g_->operators();
  const std::size_t from = level_begin_.back(), to = dist_.size();
  std::vector<std::uint32_t> seen(ops.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint64_t> next(2 * w), member(2 * w);
  bool full = false;
  for (std::size_t m = from; m < to && !full; ++m) {
    if (stop_requested(stop)) {
      full = true;  // rolled back below, as a level too large
      break;
    }
    auto consider = [&](std::uint32_t o) {
      if (full || seen[o] == m) return;
      seen[o] = static_cast<std::uint32_t>(m);
      const std::uint64_t* pos = masks_.data() + m * 2 * w;
      const std::uint64_t* neg = pos + w;
      const Operator& op = ops[o];
      // Not when it undoes a fact that must hold or makes one that must not.
      for (std::uint32_t f : op.del) {
        if (test_bit(pos, f)) return;
      }
      for (std::uint32_t f : op.add) {
        if (test_bit(neg, f)) return;
      }
      std::copy(pos, pos + 2 * w, next.begin());
      for (std::uint32_t f : op.add) clear_bit(next.data(), f);
      for (std::uint32_t f : op.del) clear_bit(next.data() + w, f);
      for (std::uint32_t f : op.pre) set_bit(next.data(), f);
      for (std::uint32_t f : op.neg) set_bit(next.data() + w, f);
      std::uint64_t both = 0;  // a fact asked both to hold and not to
      for (std::size_t i = 0; i < w; ++i) both |= next[i] & next[w + i];
      if (both != 0) return;
      if (add(next, static_cast<std::uint32_t>(m), o) && dist_.size() - to > max_members) full = true;
    };
    // A copy: add() may move masks_.
    member.assign(masks_.begin() + static_cast<std::ptrdiff_t>(m * 2 * w),
                  masks_.begin() + static_cast<std::ptrdiff_t>((m + 1) * 2 * w));
    for_each_bit(member.data(), w, [&](std::uint32_t f) {
      for (std::uint32_t o : g_->achievers(f)) consider(o);
    });
    for_each_bit(member.data() + w, w, [&](std::uint32_t f) {
      for (std::uint32_t o : deleters_[f]) consider(o);
    });
  }
  if (full || dist_.size() == to) {  // too large, or nothing new: keep the levels so far
    for (std::size_t m = to; m < dist_.size(); ++m) {
      known_.erase(std::vector<std::uint64_t>(masks_.begin() + static_cast<std::ptrdiff_t>(m * 2 * w),
                                              masks_.begin() + static_cast<std::ptrdiff_t>((m + 1) * 2 * w)));
    }
    masks_.resize(to * 2 * w);
    dist_.resize(to);
    op_.resize(to);
    next_.resize(to);
    stopped_ = true;
    return false;
  }
  ++depth_;
  level_begin_.push_back(static_cast<std::uint32_t>(to));
  std::vector<std::uint32_t> level(dist_.size() - to);
  for (std::size_t i = 0; i < level.size(); ++i) level[i] = static_cast<std::uint32_t>(to + i);
  std::vector<std::uint8_t> decided(g_->num_facts(), 0);
  roots_.push_back(build_node(level.data(), level.data() + level.size(), decided));
  return true;
}

std::uint32_t GoalPerimeter::build_node(std::uint32_t* begin, std::uint32_t* end, std::vector<std::uint8_t>& decided) {
  if (begin == end) return kNone;
  // The fact that most of the members name (as needed or as forbidden) and
  // no test above decides; none, or a single member left: a leaf.
  std::uint32_t split = kLeaf;
  if (end - begin > 1) {
    named_.clear();
    auto name = [&](std::uint32_t f) {
      if (!decided[f] && count_[f]++ == 0) named_.push_back(f);
    };
    for (const std::uint32_t* m = begin; m != end; ++m) {
      const std::uint64_t* pos = masks_.data() + std::size_t{*m} * 2 * words_;
      for_each_bit(pos, words_, name);        // needed
      for_each_bit(pos + words_, words_, name);  // forbidden
    }
    for (std::uint32_t f : named_) {
      if (split == kLeaf || count_[f] > count_[split] || (count_[f] == count_[split] && f < split)) split = f;
    }
    for (std::uint32_t f : named_) count_[f] = 0;
  }
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(Node{split, kNone, kNone, kNone, 0, 0});
  if (split == kLeaf) {  // members are in the order of their distance
    nodes_[id].first = static_cast<std::uint32_t>(leaf_members_.size());
    leaf_members_.insert(leaf_members_.end(), begin, end);
    nodes_[id].last = static_cast<std::uint32_t>(leaf_members_.size());
    return id;
  }
  // Stable three-way partition: those that need the fact, forbid it, ignore it.
  auto side = [&](std::uint32_t m) {
    const std::uint64_t* pos = masks_.data() + std::size_t{m} * 2 * words_;
    return test_bit(pos, split) ? 0 : test_bit(pos + words_, split) ? 1 : 2;
  };
  partition_.assign(begin, end);
  std::uint32_t* out = begin;
  std::uint32_t* cut[3];
  for (int k = 0; k < 3; ++k) {
    for (std::uint32_t m : partition_) {
      if (side(m) == k) *out++ = m;
    }
    cut[k] = out;
  }
  decided[split] = 1;
  const std::uint32_t y = build_node(begin, cut[0], decided);
  const std::uint32_t n = build_node(cut[0], cut[1], decided);
  const std::uint32_t e = build_node(cut[1], cut[2], decided);
  decided[split] = 0;
  nodes_[id].yes = y;
  nodes_[id].no = n;
  nodes_[id].either = e;
  return id;
}

void GoalPerimeter::lookup(std::uint32_t node, const std::uint64_t* bits, int& best, std::uint32_t& member) const {
  while (node != kNone) {
    const Node& n = nodes_[node];
    if (n.fact == kLeaf) {
      for (std::uint32_t i = n.first; i != n.last; ++i) {
        const std::uint32_t m = leaf_members_[i];
        if (best >= 0 && dist_[m] >= best) break;  // the rest are no nearer
        if (satisfies(bits, m)) {
          best = dist_[m];
          member = m;
          break;
        }
      }
      return;
    }
    if (n.either != kNone) lookup(n.either, bits, best, member);
    node = GroundedTask::holds(bits, n.fact) ? n.yes : n.no;
  }
}

int GoalPerimeter::distance(const std::uint64_t* bits, std::uint32_t& member) const {
  int best = -1;
  for (std::size_t j = 0; j < roots_.size() && best < 0; ++j) lookup(roots_[j], bits, best, member);
  return best;
}

std::vector<std::uint32_t> GoalPerimeter::path_to_goal(std::uint32_t member) const {
  std::vector<std::uint32_t> ops;
  for (std::uint32_t m = member; dist_[m] != 0; m = next_[m]) ops.push_back(op_[m]);
  return ops;
}

}  // namespace atomplan::planner
