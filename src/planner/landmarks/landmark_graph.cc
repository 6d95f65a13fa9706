#include "planner/landmarks/landmark_graph.h"

#include <algorithm>
#include <deque>

#include <absl/container/flat_hash_map.h>

#include "planner/landmarks/goal_agenda.h"
#include "util/scc.h"

namespace atomplan::planner {
namespace {

// The facts reachable from `init` in the delete relaxation, never firing an
// operator that adds `without`.
std::vector<char> reachable_without(const GroundedTask& t, const std::vector<std::vector<std::uint32_t>>& by_pre,
                                    const std::uint64_t* init, std::uint32_t without) {
  const auto& ops = t.operators();
  std::vector<char> reached(t.num_facts(), 0);
  std::vector<std::uint32_t> unsat(ops.size());
  std::vector<std::uint32_t> queue;
  auto fire = [&](std::uint32_t o) {
    const auto& add = ops[o].add;
    if (std::find(add.begin(), add.end(), without) != add.end()) return;
    for (std::uint32_t f : add) {
      if (!reached[f]) reached[f] = 1, queue.push_back(f);
    }
    // Conditional effects as if their conditions held (more is reached: the
    // landmarks found stay landmarks), but not one that adds `without`.
    for (const CondEffect& e : ops[o].cond) {
      if (std::find(e.add.begin(), e.add.end(), without) != e.add.end()) continue;
      for (std::uint32_t f : e.add) {
        if (!reached[f]) reached[f] = 1, queue.push_back(f);
      }
    }
  };
  for (std::uint32_t f = 0; f < t.num_facts(); ++f) {
    if ((init[f / 64] >> (f % 64)) & 1U) reached[f] = 1, queue.push_back(f);
  }
  for (std::uint32_t o = 0; o < ops.size(); ++o) {
    unsat[o] = static_cast<std::uint32_t>(ops[o].pre.size());
    if (unsat[o] == 0) fire(o);
  }
  for (std::size_t i = 0; i < queue.size(); ++i) {
    for (std::uint32_t o : by_pre[queue[i]]) {
      if (--unsat[o] == 0) fire(o);
    }
  }
  return reached;
}

}  // namespace

LandmarkGraph LandmarkGraph::find(const GroundedTask& t, const std::uint64_t* init, const StopFlag* stop) {
  const auto& ops = t.operators();
  std::vector<std::vector<std::uint32_t>> by_pre(t.num_facts());
  for (std::uint32_t o = 0; o < ops.size(); ++o) {
    for (std::uint32_t f : ops[o].pre) by_pre[f].push_back(o);
  }
  LandmarkGraph g;
  absl::flat_hash_map<std::uint32_t, std::uint32_t> index;  // fact -> landmark
  std::deque<std::uint32_t> open;
  auto add = [&](std::uint32_t fact, bool goal) {
    auto [it, fresh] = index.try_emplace(fact, static_cast<std::uint32_t>(g.facts.size()));
    if (fresh) {
      g.facts.push_back(fact);
      g.parents.emplace_back();
      g.is_goal.push_back(goal ? 1 : 0);
      open.push_back(it->second);
    }
    if (goal) g.is_goal[it->second] = 1;
    return it->second;
  };
  for (std::uint32_t f : t.goal_facts()) add(f, true);
  while (!open.empty() && !stop_requested(stop)) {
    const std::uint32_t lm = open.front();
    open.pop_front();
    const std::uint32_t fact = g.facts[lm];
    if ((init[fact / 64] >> (fact % 64)) & 1U) continue;  // true at the start: nothing before it
    std::vector<char> reach = reachable_without(t, by_pre, init, fact);
    std::vector<std::uint32_t> shared;
    bool first = true;
    for (std::uint32_t o : t.achievers(fact)) {
      const auto& pre = ops[o].pre;  // sorted
      if (!std::all_of(pre.begin(), pre.end(), [&](std::uint32_t p) { return reach[p] != 0; })) continue;
      if (first) {
        shared = pre;
        first = false;
      } else {
        std::vector<std::uint32_t> both;
        std::set_intersection(shared.begin(), shared.end(), pre.begin(), pre.end(), std::back_inserter(both));
        shared.swap(both);
      }
    }
    for (std::uint32_t p : shared) {
      std::uint32_t before = add(p, false);
      auto& ps = g.parents[lm];
      if (before != lm && std::find(ps.begin(), ps.end(), before) == ps.end()) ps.push_back(before);
    }
  }
  return g;
}

}  // namespace atomplan::planner
