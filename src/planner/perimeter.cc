#include "planner/perimeter.h"

#include <algorithm>
#include <limits>

#include <absl/container/flat_hash_set.h>

namespace atomplan::planner {

GoalPerimeter GoalPerimeter::build(const GroundedTask& g, unsigned depth, std::size_t max_members) {
  GoalPerimeter p;
  const std::size_t w = g.words();
  p.words_ = w;
  if (!g.goal_is_ground()) return p;
  const std::vector<Operator>& ops = g.operators();
  std::vector<std::vector<std::uint32_t>> deleters(g.num_facts());
  for (std::uint32_t o = 0; o < ops.size(); ++o) {
    for (std::uint32_t f : ops[o].del) deleters[f].push_back(o);
  }
  auto bit = [](std::vector<std::uint64_t>& m, std::size_t at, std::uint32_t f) {
    m[at + f / 64] |= std::uint64_t{1} << (f % 64);
  };
  // An operator's facts as masks: preconditions, negative ones, adds, deletes.
  std::vector<std::uint64_t> om(ops.size() * 4 * w, 0);
  for (std::size_t o = 0; o < ops.size(); ++o) {
    for (std::uint32_t f : ops[o].pre) bit(om, o * 4 * w, f);
    for (std::uint32_t f : ops[o].neg) bit(om, o * 4 * w + w, f);
    for (std::uint32_t f : ops[o].add) bit(om, o * 4 * w + 2 * w, f);
    for (std::uint32_t f : ops[o].del) bit(om, o * 4 * w + 3 * w, f);
  }

  absl::flat_hash_set<std::vector<std::uint64_t>> known;
  std::vector<std::uint64_t> goal(2 * w, 0);
  for (std::uint32_t f : g.goal_facts()) bit(goal, 0, f);
  for (std::uint32_t f : g.goal_negative_facts()) bit(goal, w, f);
  p.masks_ = goal;
  p.dist_.push_back(0);
  p.op_.push_back(0);
  p.next_.push_back(0);
  known.insert(goal);

  std::vector<std::uint32_t> seen(ops.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint64_t> next(2 * w);
  std::size_t from = 0;
  for (unsigned j = 1; j <= depth; ++j) {
    const std::size_t to = p.dist_.size();
    bool full = false;
    for (std::size_t m = from; m < to && !full; ++m) {
      auto consider = [&](std::uint32_t o) {
        if (seen[o] == m) return;
        seen[o] = static_cast<std::uint32_t>(m);
        const std::uint64_t* pos = p.masks_.data() + m * 2 * w;
        const std::uint64_t* neg = pos + w;
        const std::uint64_t* pre = om.data() + std::size_t{o} * 4 * w;
        const std::uint64_t *opneg = pre + w, *add = pre + 2 * w, *del = pre + 3 * w;
        std::uint64_t bad = 0;
        for (std::size_t i = 0; i < w; ++i) {
          next[i] = (pos[i] & ~add[i]) | pre[i];
          next[w + i] = (neg[i] & ~del[i]) | opneg[i];
          // It undoes a fact that must hold, makes one that must not, or the
          // result asks a fact both to hold and not to.
          bad |= (del[i] & pos[i]) | (add[i] & neg[i]) | (next[i] & next[w + i]);
        }
        if (bad != 0 || !known.insert(next).second) return;
        if (p.dist_.size() - to >= max_members) {
          full = true;
          return;
        }
        p.masks_.insert(p.masks_.end(), next.begin(), next.end());
        p.dist_.push_back(static_cast<std::uint8_t>(j));
        p.op_.push_back(o);
        p.next_.push_back(static_cast<std::uint32_t>(m));
      };
      for (std::size_t i = 0; i < w; ++i) {
        for (std::uint64_t word = p.masks_[m * 2 * w + i]; word != 0; word &= word - 1) {
          const auto f = static_cast<std::uint32_t>(i * 64 + static_cast<std::size_t>(__builtin_ctzll(word)));
          for (std::uint32_t o : g.achievers(f)) consider(o);
        }
        for (std::uint64_t word = p.masks_[m * 2 * w + w + i]; word != 0; word &= word - 1) {
          const auto f = static_cast<std::uint32_t>(i * 64 + static_cast<std::size_t>(__builtin_ctzll(word)));
          for (std::uint32_t o : deleters[f]) consider(o);
        }
      }
    }
    if (full) {  // this level would be too large: keep the whole ones before it
      p.masks_.resize(to * 2 * w);
      p.dist_.resize(to);
      p.op_.resize(to);
      p.next_.resize(to);
      break;
    }
    p.depth_ = j;
    if (p.dist_.size() == to) break;  // nothing regresses further
    from = to;
  }

  // The index: each member under the fact it needs that fewest members need.
  std::vector<std::uint32_t> uses(g.num_facts(), 0), key(p.dist_.size(), 0);
  auto each_pos = [&](std::size_t m, auto&& fn) {
    for (std::size_t i = 0; i < w; ++i) {
      for (std::uint64_t word = p.masks_[m * 2 * w + i]; word != 0; word &= word - 1) {
        fn(static_cast<std::uint32_t>(i * 64 + static_cast<std::size_t>(__builtin_ctzll(word))));
      }
    }
  };
  for (std::size_t m = 0; m < p.dist_.size(); ++m) each_pos(m, [&](std::uint32_t f) { ++uses[f]; });
  p.fact_begin_.assign(g.num_facts() + 1, 0);
  for (std::size_t m = 0; m < p.dist_.size(); ++m) {
    std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
    each_pos(m, [&](std::uint32_t f) {
      if (best == std::numeric_limits<std::uint32_t>::max() || uses[f] < uses[best]) best = f;
    });
    key[m] = best;
    if (best == std::numeric_limits<std::uint32_t>::max()) {
      p.unkeyed_.push_back(static_cast<std::uint32_t>(m));
    } else {
      ++p.fact_begin_[best + 1];
    }
  }
  for (std::size_t f = 0; f < g.num_facts(); ++f) p.fact_begin_[f + 1] += p.fact_begin_[f];
  p.by_fact_.resize(p.fact_begin_.back());
  std::vector<std::uint32_t> fill(p.fact_begin_.begin(), p.fact_begin_.end() - 1);
  for (std::size_t m = 0; m < p.dist_.size(); ++m) {
    if (key[m] != std::numeric_limits<std::uint32_t>::max()) p.by_fact_[fill[key[m]]++] = static_cast<std::uint32_t>(m);
  }
  p.keys_.assign(w, 0);
  for (std::size_t f = 0; f < g.num_facts(); ++f) {
    if (p.fact_begin_[f + 1] != p.fact_begin_[f]) p.keys_[f / 64] |= std::uint64_t{1} << (f % 64);
  }
  return p;
}

int GoalPerimeter::distance(const std::uint64_t* bits, std::uint32_t& member) const {
  int best = -1;
  auto test = [&](std::uint32_t m) {
    if ((best < 0 || dist_[m] < best) && satisfies(bits, m)) {
      best = dist_[m];
      member = m;
    }
  };
  for (std::uint32_t m : unkeyed_) test(m);
  for (std::size_t w = 0; w < keys_.size(); ++w) {
    for (std::uint64_t word = bits[w] & keys_[w]; word != 0; word &= word - 1) {
      const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(word));
      for (std::uint32_t i = fact_begin_[f], e = fact_begin_[f + 1]; i != e; ++i) test(by_fact_[i]);
    }
  }
  return best;
}

std::vector<std::uint32_t> GoalPerimeter::path_to_goal(std::uint32_t member) const {
  std::vector<std::uint32_t> ops;
  for (std::uint32_t m = member; dist_[m] != 0; m = next_[m]) ops.push_back(op_[m]);
  return ops;
}

}  // namespace atomplan::planner
