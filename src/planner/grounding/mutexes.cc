#include "planner/grounding/mutexes.h"

#include <algorithm>

#include "util/bits.h"

namespace atomplan::planner {

FactMutexes FactMutexes::compute(const GroundedTask& g, const std::uint64_t* initial, std::size_t max_work,
                                 const StopFlag* stop) {
  FactMutexes m;
  const std::size_t n = g.num_facts(), w = g.words();
  const std::vector<Operator>& ops = g.operators();
  if (n == 0 || ops.size() * n > max_work) return m;
  m.words_ = w;
  m.facts_ = n;
  m.rows_.assign(n * w, 0);
  auto row = [&](std::uint32_t f) { return m.rows_.data() + std::size_t{f} * w; };
  for_each_bit(initial, w, [&](std::uint32_t f) {
    for (std::size_t i = 0; i < w; ++i) row(f)[i] |= initial[i];
  });
  std::vector<std::uint64_t> with(w);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < ops.size(); ++k) {
      const Operator& op = ops[k];
      if ((k & 4095) == 0 && stop_requested(stop)) return FactMutexes{};
      // Applicable when its preconditions are pairwise reachable (each with
      // itself: reachable at all).
      bool applicable = true;
      for (std::uint32_t p : op.pre) {
        for (std::uint32_t q : op.pre) applicable = applicable && test_bit(row(p), q);
      }
      if (!applicable) continue;
      // `with`: the facts reachable with every precondition (with none: that
      // are reachable at all), less those it deletes, and what it adds.
      if (op.pre.empty()) {
        std::fill(with.begin(), with.end(), 0);
        for (std::uint32_t f = 0; f < n; ++f) {
          if (test_bit(row(f), f)) set_bit(with.data(), f);
        }
      } else {
        std::copy(row(op.pre[0]), row(op.pre[0]) + w, with.begin());
        for (std::uint32_t p : op.pre) {
          for (std::size_t i = 0; i < w; ++i) with[i] &= row(p)[i];
        }
      }
      for (std::uint32_t f : op.del) clear_bit(with.data(), f);
      for (std::uint32_t f : op.add) set_bit(with.data(), f);
      // Each added fact becomes reachable with all of `with`.
      for (std::uint32_t a : op.add) {
        std::uint64_t* r = row(a);
        for (std::size_t i = 0; i < w; ++i) {
          const std::uint64_t fresh = with[i] & ~r[i];
          if (fresh == 0) continue;
          changed = true;
          r[i] |= fresh;
          for_each_bit(&fresh, 1, [&](std::uint32_t b) { set_bit(row(static_cast<std::uint32_t>(i * 64 + b)), a); });
        }
      }
    }
  }
  return m;
}

bool FactMutexes::consistent(const std::uint64_t* facts) const {
  if (!computed()) return true;
  bool ok = true;
  for_each_bit(facts, words_, [&](std::uint32_t f) {
    const std::uint64_t* r = rows_.data() + std::size_t{f} * words_;
    for (std::size_t i = 0; i < words_ && ok; ++i) {
      if ((facts[i] & ~r[i]) != 0) ok = false;
    }
  });
  return ok;
}

std::size_t FactMutexes::count() const {
  auto row = [&](std::uint32_t f) { return rows_.data() + std::size_t{f} * words_; };
  std::size_t mutex = 0;
  for (std::uint32_t f = 0; f < facts_; ++f) {
    if (!test_bit(row(f), f)) continue;
    for (std::uint32_t g = f + 1; g < facts_; ++g) {
      if (test_bit(row(g), g) && !test_bit(row(f), g)) ++mutex;
    }
  }
  return mutex;
}

std::vector<std::uint32_t> FactMutexes::dead_ends(const GroundedTask& g, const std::vector<std::uint32_t>& goal,
                                                  const std::uint64_t* initial, std::size_t max_work,
                                                  const StopFlag* stop) const {
  std::vector<std::uint32_t> dead;
  if (!computed() || goal.empty()) return dead;
  const std::vector<Operator>& ops = g.operators();
  std::vector<std::vector<std::uint32_t>> achievers(facts_);
  for (std::uint32_t o = 0; o < ops.size(); ++o) {
    for (std::uint32_t f : ops[o].add) achievers[f].push_back(o);
  }
  auto row = [&](std::uint32_t f) { return rows_.data() + std::size_t{f} * words_; };
  std::vector<std::uint64_t> have(words_);
  std::vector<std::uint32_t> missing;
  std::size_t work = 0;
  for (std::uint32_t f = 0; f < facts_; ++f) {
    if ((f & 255) == 0 && stop_requested(stop)) break;
    if (!test_bit(row(f), f) || test_bit(initial, f)) continue;  // unreachable, or true at the start
    std::copy(row(f), row(f) + words_, have.begin());
    auto goal_in = [&] {
      return std::all_of(goal.begin(), goal.end(), [&](std::uint32_t q) { return test_bit(have.data(), q); });
    };
    if (goal_in()) continue;
    // The facts mutex with f (the others are in `have` already), added back
    // round by round as some achiever's preconditions are all in.
    missing.clear();
    for (std::size_t w = 0; w < words_; ++w) {
      std::uint64_t out = ~have[w];
      if (w + 1 == words_ && facts_ % 64 != 0) out &= (std::uint64_t{1} << (facts_ % 64)) - 1;
      for_each_bit(&out, 1, [&](std::uint32_t b) {
        const auto q = static_cast<std::uint32_t>(w * 64 + b);
        if (!achievers[q].empty()) missing.push_back(q);
      });
    }
    work += words_ + missing.size();
    bool alive = false;
    for (bool changed = true; changed && !alive && work <= max_work;) {
      changed = false;
      for (std::size_t i = 0; i < missing.size(); ++i) {
        const std::uint32_t q = missing[i];
        for (std::uint32_t o : achievers[q]) {
          work += ops[o].pre.size() + 1;
          if (!std::all_of(ops[o].pre.begin(), ops[o].pre.end(),
                           [&](std::uint32_t p) { return test_bit(have.data(), p); })) {
            continue;
          }
          set_bit(have.data(), q);
          missing[i--] = missing.back();
          missing.pop_back();
          changed = true;
          break;
        }
      }
      alive = goal_in();
    }
    if (work > max_work) break;  // f not decided
    if (!alive) dead.push_back(f);
  }
  return dead;
}

}  // namespace atomplan::planner
