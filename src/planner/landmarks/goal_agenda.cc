#include "planner/landmarks/goal_agenda.h"

#include <algorithm>
#include <iterator>

#include "util/scc.h"

namespace atomplan::planner {
namespace {

using Facts = std::vector<std::uint32_t>;
constexpr std::uint32_t kNone = ~std::uint32_t{0};

// The intersection of a list (over `ops`) of sorted fact lists.
Facts shared(const std::vector<Operator>& all, const std::vector<std::uint32_t>& ops, Facts Operator::*member) {
  if (ops.empty()) return {};
  Facts common = all[ops[0]].*member;
  Facts tmp;
  for (std::size_t i = 1; i < ops.size() && !common.empty(); ++i) {
    const Facts& next = all[ops[i]].*member;
    tmp.clear();
    std::set_intersection(common.begin(), common.end(), next.begin(), next.end(), std::back_inserter(tmp));
    common.swap(tmp);
  }
  return common;
}

bool meet(const Facts& a, const Facts& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return true;
    if (*i < *j) {
      ++i;
    } else {
      ++j;
    }
  }
  return false;
}

// Calls visit(l) once for each landmark ancestor l of landmark `from` (its
// parents, theirs, and so on); `seen` (a 0 per landmark) comes back all 0.
template <typename Visit>
void for_each_ancestor(const LandmarkGraph& g, std::uint32_t from, std::vector<char>& seen, Visit visit) {
  std::vector<std::uint32_t> open(g.parents[from]), visited;
  while (!open.empty()) {
    const std::uint32_t l = open.back();
    open.pop_back();
    if (seen[l]) continue;
    seen[l] = 1;
    visited.push_back(l);
    visit(l);
    open.insert(open.end(), g.parents[l].begin(), g.parents[l].end());
  }
  for (std::uint32_t l : visited) seen[l] = 0;
}

Facts distinct_goals(const GroundedTask& task) {
  Facts goals = task.goal_facts();
  std::sort(goals.begin(), goals.end());
  goals.erase(std::unique(goals.begin(), goals.end()), goals.end());
  return goals;
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> goal_orderings(const GroundedTask& task) {
  return reasonable_orderings(task, {});
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> reasonable_orderings(const GroundedTask& task,
                                                                          const std::vector<std::uint32_t>& others,
                                                                          const LandmarkGraph* landmarks) {
  if (!task.goal_is_ground()) return {};
  const Facts goals = distinct_goals(task);
  const std::size_t ng = goals.size();
  Facts facts = goals;  // the goals first, then the other facts
  for (std::uint32_t f : others) {
    if (!std::binary_search(goals.begin(), goals.end(), f)) facts.push_back(f);
  }
  const std::size_t n = facts.size();

  const auto& ops = task.operators();
  // Per fact, once: the preconditions all its achievers share.
  std::vector<Facts> needs(task.num_facts());
  std::vector<char> needs_known(task.num_facts(), 0);
  auto needs_of = [&](std::uint32_t f) -> const Facts& {
    if (!needs_known[f]) {
      needs[f] = shared(ops, task.achievers(f), &Operator::pre);
      needs_known[f] = 1;
    }
    return needs[f];
  };

  // Per fact: its landmark (if it is one), whose ancestors it needs too.
  std::vector<std::uint32_t> landmark_of;
  std::vector<char> lm_seen(landmarks != nullptr ? landmarks->facts.size() : 0, 0);
  if (landmarks != nullptr) {
    landmark_of.assign(task.num_facts(), kNone);
    for (std::uint32_t i = 0; i < landmarks->facts.size(); ++i) landmark_of[landmarks->facts[i]] = i;
  }

  std::vector<Facts> destroyed(ng), needed(n);  // per goal: what reaching it ends; per fact: what it needs
  std::vector<char> mark(task.num_facts(), 0);
  for (std::size_t i = 0; i < ng; ++i) destroyed[i] = shared(ops, task.achievers(goals[i]), &Operator::del);
  for (std::size_t i = 0; i < n; ++i) {
    Facts stack(needs_of(facts[i]));
    Facts& out = needed[i];
    while (!stack.empty()) {
      std::uint32_t f = stack.back();
      stack.pop_back();
      if (mark[f] || f == facts[i]) continue;
      mark[f] = 1;
      out.push_back(f);
      for (std::uint32_t p : needs_of(f)) stack.push_back(p);
    }
    if (i >= ng && !landmark_of.empty() && landmark_of[facts[i]] != kNone) {  // and its landmark ancestors
      for_each_ancestor(*landmarks, landmark_of[facts[i]], lm_seen, [&](std::uint32_t l) {
        const std::uint32_t f = landmarks->facts[l];
        if (!mark[f] && f != facts[i]) {
          mark[f] = 1;
          out.push_back(f);
        }
      });
    }
    for (std::uint32_t f : out) mark[f] = 0;
    std::sort(out.begin(), out.end());
  }

  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t a = 0; a < ng; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b) continue;
      if (meet(needed[b], destroyed[a])) out.emplace_back(facts[b], goals[a]);  // reaching a would end what b needs
      if (b < ng && std::binary_search(destroyed[a].begin(), destroyed[a].end(), goals[b])) {
        out.emplace_back(goals[a], goals[b]);
      }
    }
  }
  return out;
}

namespace {

using Orderings = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// Per distinct goal (sorted), its entry in the goal agenda by the orderings
// between goals (others are skipped); and how many entries there are.
std::pair<std::vector<int>, int> goal_layers(const Facts& goals, const Orderings& orderings) {
  const std::size_t n = goals.size();
  // before[i]: the goals that come after goal i.
  std::vector<std::vector<std::size_t>> before(n);
  for (auto [b, a] : orderings) {
    if (!std::binary_search(goals.begin(), goals.end(), b)) continue;  // a landmark before a goal
    auto i = static_cast<std::size_t>(std::lower_bound(goals.begin(), goals.end(), b) - goals.begin());
    auto j = static_cast<std::size_t>(std::lower_bound(goals.begin(), goals.end(), a) - goals.begin());
    before[i].push_back(j);
  }
  // Cycles merge into one component; components come numbered so that a
  // component's successors have smaller numbers. Layer = the longest chain before it.
  const std::vector<int> comp = strongly_connected(before);
  const int comps = 1 + *std::max_element(comp.begin(), comp.end());
  std::vector<int> layer(static_cast<std::size_t>(comps), 0);
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(comps));
  for (std::size_t v = 0; v < n; ++v) members[static_cast<std::size_t>(comp[v])].push_back(v);
  for (int c = comps - 1; c >= 0; --c) {
    for (std::size_t v : members[static_cast<std::size_t>(c)]) {
      for (std::size_t w : before[v]) {
        if (comp[w] != c) {
          auto& lw = layer[static_cast<std::size_t>(comp[w])];
          lw = std::max(lw, layer[static_cast<std::size_t>(c)] + 1);
        }
      }
    }
  }
  std::vector<int> of(n);
  for (std::size_t v = 0; v < n; ++v) of[v] = layer[static_cast<std::size_t>(comp[v])];
  return {of, 1 + *std::max_element(layer.begin(), layer.end())};
}

}  // namespace

std::vector<std::vector<std::uint32_t>> goal_agenda(const GroundedTask& task) {
  if (!task.goal_is_ground()) return {};
  const Facts goals = distinct_goals(task);
  if (goals.size() <= 1) return {goals};
  auto [layer, layers] = goal_layers(goals, goal_orderings(task));
  std::vector<std::vector<std::uint32_t>> agenda(static_cast<std::size_t>(layers));
  for (std::size_t v = 0; v < goals.size(); ++v) agenda[static_cast<std::size_t>(layer[v])].push_back(goals[v]);
  return agenda;
}

Agenda landmark_agenda(const GroundedTask& task, const LandmarkGraph& landmarks, const std::uint64_t* start) {
  Agenda out;
  if (!task.goal_is_ground()) return out;
  const Facts goals = distinct_goals(task);
  if (goals.empty()) return out;
  // The landmarks false at the start that are not goals; each goes into the
  // entry just before the first of the goals it is ordered before.
  Facts others;
  for (std::uint32_t f : landmarks.facts) {
    if (!GroundedTask::holds(start, f) && !std::binary_search(goals.begin(), goals.end(), f)) others.push_back(f);
  }
  std::sort(others.begin(), others.end());
  const Orderings orderings = reasonable_orderings(task, others, &landmarks);  // between goals too
  auto [layer, layers] = goal_layers(goals, orderings);
  auto other = [&](std::uint32_t f) {
    auto i = std::lower_bound(others.begin(), others.end(), f);
    return i != others.end() && *i == f ? static_cast<std::size_t>(i - others.begin()) : others.size();
  };
  std::vector<std::vector<std::uint32_t>> before(others.size());  // per landmark: the goals it comes before
  for (auto [b, a] : orderings) {
    const std::size_t i = other(b);
    if (i != others.size()) before[i].push_back(a);  // (not one between goals)
  }
  for (auto& v : before) std::sort(v.begin(), v.end());
  // An ordering is left out where a landmark before this one is ordered
  // before the same goal: holding(c) needs clear(c), and it is clear(c) that
  // the goal would keep from being reached (no detour through holding(c)).
  std::vector<std::uint32_t> index_of(task.num_facts(), ~std::uint32_t{0});
  for (std::uint32_t l = 0; l < landmarks.facts.size(); ++l) index_of[landmarks.facts[l]] = l;
  std::vector<int> at(others.size(), layers);  // the first entry of a goal it precedes
  std::vector<char> seen(landmarks.facts.size(), 0);
  for (std::size_t i = 0; i < others.size(); ++i) {
    if (before[i].empty()) continue;
    std::vector<std::uint32_t> implied;  // goals an earlier landmark comes before
    for_each_ancestor(landmarks, index_of[others[i]], seen, [&](std::uint32_t l) {
      const std::size_t k = other(landmarks.facts[l]);
      if (k != others.size()) implied.insert(implied.end(), before[k].begin(), before[k].end());
    });
    std::sort(implied.begin(), implied.end());
    for (std::uint32_t a : before[i]) {
      if (std::binary_search(implied.begin(), implied.end(), a)) continue;
      const auto j = static_cast<std::size_t>(std::lower_bound(goals.begin(), goals.end(), a) - goals.begin());
      at[i] = std::min(at[i], layer[j]);
    }
  }
  // Entry 2k + 1 holds the goals of layer k, entry 2k the landmarks before
  // them; empty entries go.
  std::vector<std::vector<std::uint32_t>> g(2 * static_cast<std::size_t>(layers)), l(g.size());
  for (std::size_t v = 0; v < goals.size(); ++v) g[2 * static_cast<std::size_t>(layer[v]) + 1].push_back(goals[v]);
  for (std::size_t i = 0; i < others.size(); ++i) {
    if (at[i] < layers) l[2 * static_cast<std::size_t>(at[i])].push_back(others[i]);
  }
  for (std::size_t e = 0; e < g.size(); ++e) {
    if (g[e].empty() && l[e].empty()) continue;
    out.goals.push_back(std::move(g[e]));
    out.landmarks.push_back(std::move(l[e]));
  }
  return out;
}

}  // namespace atomplan::planner
