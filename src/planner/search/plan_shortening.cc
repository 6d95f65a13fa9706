#include "planner/search/plan_shortening.h"

#include <chrono>

#include <absl/container/flat_hash_map.h>

#include "planner/heuristics/registry.h"
#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/breadth_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/packed_states.h"
#include "planner/search/paper.h"
#include "planner/search/portfolio.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_registry.h"
#include "planner/search/state_space.h"

namespace atomplan::planner {
namespace {

using Bits = std::vector<std::uint64_t>;

struct BitsHash {
  std::size_t operator()(const Bits& b) const {
    std::uint64_t h = 0x243f6a8885a308d3ULL;
    for (std::uint64_t w : b) h = (h ^ w) * 0x9e3779b97f4a7c15ULL, h ^= h >> 31;
    return static_cast<std::size_t>(h);
  }
};

// Cuts out every stretch between two visits of one state.
std::vector<std::uint32_t> without_loops(const GroundedTask& g, const Bits& init, std::vector<std::uint32_t> ops) {
  std::vector<Bits> states{init};
  for (std::uint32_t o : ops) {
    Bits next(g.words());
    g.apply(o, states.back().data(), next.data());
    states.push_back(std::move(next));
  }
  absl::flat_hash_map<Bits, std::size_t, BitsHash> last;  // state -> its last position
  for (std::size_t i = 0; i < states.size(); ++i) last[states[i]] = i;
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < ops.size();) {
    std::size_t j = last[states[i]];
    if (j > i) {
      i = j;  // skip the loop back to this state
      continue;
    }
    out.push_back(ops[i]);
    ++i;
  }
  return out;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> operator_ids(const GroundedTask& g, const std::vector<Transition>& plan) {
  absl::flat_hash_map<std::pair<int, std::vector<Handle>>, std::uint32_t> wanted;
  for (const Transition& t : plan) wanted.emplace(std::pair{t.action, t.values}, UINT32_MAX);
  std::size_t found = 0;
  for (std::uint32_t o = 0; o < g.operators().size() && found < wanted.size(); ++o) {
    auto it = wanted.find(std::pair{g.operators()[o].action, g.operators()[o].values});
    if (it != wanted.end() && it->second == UINT32_MAX) it->second = o, ++found;
  }
  if (found < wanted.size()) return std::nullopt;
  std::vector<std::uint32_t> ops;
  ops.reserve(plan.size());
  for (const Transition& t : plan) ops.push_back(wanted.at(std::pair{t.action, t.values}));
  return ops;
}

std::vector<Transition> shorten_plan(GroundedTask& g, const Task& task, const std::vector<Transition>& plan) {
  std::optional<std::vector<std::uint32_t>> steps = operator_ids(g, plan);
  if (!steps) return plan;
  std::vector<std::uint32_t> ops = std::move(*steps);

  const Bits init = g.pack(task.initial);
  ops = without_loops(g, init, std::move(ops));
  // Greedy action elimination, from the front.
  Bits s = init, t(g.words());
  for (std::size_t i = 0; i < ops.size();) {
    // Try without ops[i], dropping what becomes inapplicable.
    std::vector<std::uint32_t> kept;
    Bits cur = s;
    for (std::size_t k = i + 1; k < ops.size(); ++k) {
      const Operator& op = g.operators()[ops[k]];
      if (!g.applicable(op, cur.data())) continue;
      g.apply(op, cur.data(), t.data());
      cur.swap(t);
      kept.push_back(ops[k]);
    }
    if (g.is_goal(cur.data())) {
      ops.resize(i);
      ops.insert(ops.end(), kept.begin(), kept.end());
      continue;  // try the new ops[i] from the same state
    }
    g.apply(ops[i], s.data(), t.data());
    s.swap(t);
    ++i;
  }
  std::vector<Transition> out;
  for (std::uint32_t o : ops) out.push_back(Transition{g.operators()[o].action, g.operators()[o].values});
  return out;
}

Polished polish_plan(GroundedTask& grounded, const Task& task, const std::vector<Transition>& plan, double seconds,
                     const ObjectSymmetries* symmetries, long long max_expansions, const StopFlag* stop) {
  Polished out{plan, false, 0};
  if (plan.empty() || !grounded.goal_is_ground()) return out;
  auto h = make_heuristic("lmcut", grounded);
  if (!h) return out;
  // A* checks its limits between expansions: skip it if one expansion (an
  // LM-cut per successor) would already take longer than the budget.
  const std::vector<std::uint64_t> init = grounded.pack(task.initial);
  const auto t0 = std::chrono::steady_clock::now();
  h.value()->compute(init.data());
  const double per_h = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::uint32_t> applicable;
  grounded.applicable_operators(init.data(), applicable);
  if (per_h * static_cast<double>(applicable.size() + 1) > seconds) return out;
  SearchLimits limits;
  limits.seconds = seconds;
  limits.max_expansions = max_expansions;
  limits.stop = stop;
  BestFirstSearch astar(task, grounded, limits, BestFirstSearch::Kind::kAStar, std::move(h.value()),
                                symmetries);
  astar.set_bound(static_cast<std::uint32_t>(std::min<long long>(task.search_cost(plan), UINT32_MAX)));
  const SearchStatus s = astar.run();
  out.expanded = astar.statistics().expanded;
  if (s == SearchStatus::kSolved) {
    out.plan = astar.plan();
    out.optimal = true;
  } else if (s == SearchStatus::kUnsolvable) {
    out.optimal = true;  // nothing shorter exists
  }
  return out;
}

}  // namespace atomplan::planner
