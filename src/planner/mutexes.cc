#include "planner/mutexes.h"

namespace atomplan::planner {
namespace {

template <typename Fn>
void each_bit(const std::uint64_t* words, std::size_t n, Fn&& fn) {
  for (std::size_t w = 0; w < n; ++w) {
    for (std::uint64_t word = words[w]; word != 0; word &= word - 1) {
      fn(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word))));
    }
  }
}

}  // namespace

FactMutexes FactMutexes::compute(const GroundedTask& g, const std::uint64_t* initial, std::size_t max_work) {
  FactMutexes m;
  const std::size_t n = g.num_facts(), w = g.words();
  const std::vector<Operator>& ops = g.operators();
  if (n == 0 || ops.size() * n > max_work) return m;
  m.words_ = w;
  m.facts_ = n;
  m.rows_.assign(n * w, 0);
  auto row = [&](std::uint32_t f) { return m.rows_.data() + std::size_t{f} * w; };
  each_bit(initial, w, [&](std::uint32_t f) {
    for (std::size_t i = 0; i < w; ++i) row(f)[i] |= initial[i];
  });
  // Operators as masks: preconditions, adds, deletes.
  std::vector<std::uint64_t> masks(ops.size() * 3 * w, 0);
  for (std::size_t o = 0; o < ops.size(); ++o) {
    std::uint64_t* pre = masks.data() + o * 3 * w;
    for (std::uint32_t f : ops[o].pre) pre[f / 64] |= std::uint64_t{1} << (f % 64);
    for (std::uint32_t f : ops[o].add) pre[w + f / 64] |= std::uint64_t{1} << (f % 64);
    for (std::uint32_t f : ops[o].del) pre[2 * w + f / 64] |= std::uint64_t{1} << (f % 64);
  }
  std::vector<std::uint64_t> with(w);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t o = 0; o < ops.size(); ++o) {
      const std::uint64_t* pre = masks.data() + o * 3 * w;
      const std::uint64_t *add = pre + w, *del = pre + 2 * w;
      // Applicable when its preconditions are pairwise reachable (each with
      // itself: reachable at all); `with`: the facts reachable with all of them.
      for (std::size_t i = 0; i < w; ++i) with[i] = ~del[i];
      if (n % 64 != 0) with[w - 1] &= (std::uint64_t{1} << (n % 64)) - 1;
      bool applicable = true;
      if (ops[o].pre.empty()) {
        for (std::size_t f = 0; f < n; ++f) {  // no preconditions: whatever is reachable at all
          if (!((row(static_cast<std::uint32_t>(f))[f / 64] >> (f % 64)) & 1U)) {
            with[f / 64] &= ~(std::uint64_t{1} << (f % 64));
          }
        }
      }
      for (std::uint32_t p : ops[o].pre) {
        const std::uint64_t* r = row(p);
        for (std::size_t i = 0; i < w; ++i) {
          if ((pre[i] & ~r[i]) != 0) applicable = false;
          with[i] &= r[i];
        }
        if (!applicable) break;
      }
      if (!applicable) continue;
      // Each added fact becomes reachable with the other adds and with `with`.
      for (std::size_t i = 0; i < w; ++i) with[i] |= add[i];
      for (std::uint32_t a : ops[o].add) {
        std::uint64_t* r = row(a);
        for (std::size_t i = 0; i < w; ++i) {
          const std::uint64_t fresh = with[i] & ~r[i];
          if (fresh == 0) continue;
          changed = true;
          r[i] |= fresh;
          const std::uint64_t bit = std::uint64_t{1} << (a % 64);
          for (std::uint64_t word = fresh; word != 0; word &= word - 1) {
            const std::size_t q = i * 64 + static_cast<std::size_t>(__builtin_ctzll(word));
            row(static_cast<std::uint32_t>(q))[a / 64] |= bit;
          }
        }
      }
    }
  }
  return m;
}

bool FactMutexes::consistent(const std::uint64_t* facts) const {
  if (!computed()) return true;
  bool ok = true;
  each_bit(facts, words_, [&](std::uint32_t f) {
    const std::uint64_t* r = rows_.data() + std::size_t{f} * words_;
    for (std::size_t i = 0; i < words_ && ok; ++i) {
      if ((facts[i] & ~r[i]) != 0) ok = false;
    }
  });
  return ok;
}

std::size_t FactMutexes::count() const {
  std::size_t mutex = 0;
  for (std::uint32_t f = 0; f < facts_; ++f) {
    if (!((rows_[std::size_t{f} * words_ + f / 64] >> (f % 64)) & 1U)) continue;
    for (std::uint32_t g = f + 1; g < facts_; ++g) {
      const bool reachable = (rows_[std::size_t{g} * words_ + g / 64] >> (g % 64)) & 1U;
      if (reachable && !((rows_[std::size_t{f} * words_ + g / 64] >> (g % 64)) & 1U)) ++mutex;
    }
  }
  return mutex;
}

}  // namespace atomplan::planner
