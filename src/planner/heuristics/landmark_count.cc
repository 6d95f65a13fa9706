#include "planner/heuristics/landmark_count.h"
#include "planner/heuristics/registry.h"

#include <algorithm>

#include "planner/landmarks/goal_agenda.h"
#include "util/scc.h"

namespace atomplan::planner {

LandmarkCount::LandmarkCount(const GroundedTask& task, CostType type) : task_(task), cost_type_(type) {}

void LandmarkCount::prepare(const std::uint64_t* init) {
  if (prepared_) return;
  prepared_ = true;
  graph_ = LandmarkGraph::find(task_, init, stop_);
  words_ = std::max<std::size_t>(1, (graph_.facts.size() + 63) / 64);
  absl::flat_hash_map<std::uint32_t, std::uint32_t> index;
  for (std::uint32_t i = 0; i < graph_.facts.size(); ++i) index[graph_.facts[i]] = i;
  children_.assign(graph_.facts.size(), {});
  for (std::uint32_t i = 0; i < graph_.facts.size(); ++i) {
    for (std::uint32_t p : graph_.parents[i]) children_[p].push_back(i);
  }
  // Reasonable orderings of landmarks before goals, except those on a cycle
  // with the other orderings (which would keep a landmark from ever being accepted).
  const std::size_t n = graph_.facts.size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> reasonable;
  for (auto [before, after] : reasonable_orderings(task_, graph_.facts)) {
    auto b = index.find(before);
    auto a = index.find(after);
    if (b != index.end() && a != index.end()) reasonable.emplace_back(b->second, a->second);
  }
  std::vector<std::vector<std::size_t>> edges(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t p : graph_.parents[i]) edges[p].push_back(i);
  }
  for (auto [b, a] : reasonable) edges[b].push_back(a);
  const std::vector<int> comp = strongly_connected(edges);
  reasonable_.assign(n, {});
  for (auto [b, a] : reasonable) {
    if (comp[b] != comp[a]) reasonable_[a].push_back(b);
  }
  scratch_.assign(words_, 0);
  weight_.assign(n, 1);
  if (cost_type_ != CostType::kOne) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const auto& by = task_.achievers(graph_.facts[i]);
      if (by.empty()) continue;
      int least = Heuristic::kInfinity;
      for (std::uint32_t o : by) least = std::min(least, task_.cost(o, cost_type_));
      weight_[i] = least;
    }
  }
}

bool LandmarkCount::ready(const std::uint64_t* acc, std::uint32_t i) const {
  auto is_accepted = [&](std::uint32_t p) { return ((acc[p / 64] >> (p % 64)) & 1U) != 0; };
  return std::all_of(graph_.parents[i].begin(), graph_.parents[i].end(), is_accepted) &&
         std::all_of(reasonable_[i].begin(), reasonable_[i].end(), is_accepted);
}

std::uint64_t* LandmarkCount::accepted(std::uint32_t id) {
  if (known_.size() <= id) {
    known_.resize(id + 1, 0);
    accepted_.resize((id + 1) * words_, 0);
  }
  return accepted_.data() + id * words_;
}

void LandmarkCount::on_initial(std::uint32_t id, const std::uint64_t* bits) {
  prepare(bits);
  std::uint64_t* acc = accepted(id);
  std::fill(acc, acc + words_, 0);
  for (std::uint32_t i = 0; i < graph_.facts.size(); ++i) {
    if (holds(bits, graph_.facts[i])) acc[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  known_[id] = 1;
}

void LandmarkCount::on_reach(std::uint32_t parent, std::uint32_t child, bool fresh, const std::uint64_t* child_bits) {
  if (!prepared_) return;
  std::copy(accepted(parent), accepted(parent) + words_, scratch_.begin());
  const std::uint64_t* from = accepted(parent);
  for (std::uint32_t i = 0; i < graph_.facts.size(); ++i) {
    if (((from[i / 64] >> (i % 64)) & 1U) || !holds(child_bits, graph_.facts[i])) continue;
    if (ready(from, i)) scratch_[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  std::uint64_t* acc = accepted(child);
  if (fresh || !known_[child]) {
    std::copy(scratch_.begin(), scratch_.end(), acc);
  } else {
    for (std::size_t w = 0; w < words_; ++w) acc[w] &= scratch_[w];  // accepted on every path
  }
  known_[child] = 1;
}

int LandmarkCount::compute(const std::uint64_t* bits) {
  prepare(bits);
  std::fill(scratch_.begin(), scratch_.end(), 0);
  for (std::uint32_t i = 0; i < graph_.facts.size(); ++i) {
    if (holds(bits, graph_.facts[i])) scratch_[i / 64] |= std::uint64_t{1} << (i % 64);
  }
  std::vector<std::uint64_t> acc = scratch_;
  return count(acc.data(), bits);
}

int LandmarkCount::compute_for(std::uint32_t id, const std::uint64_t* bits) {
  if (!prepared_ || id >= known_.size() || !known_[id]) return compute(bits);
  return count(accepted(id), bits);
}

int LandmarkCount::count(const std::uint64_t* acc, const std::uint64_t* bits) {
  auto is_accepted = [&](std::uint32_t i) { return ((acc[i / 64] >> (i % 64)) & 1U) != 0; };
  long long h = 0;
  preferred_.clear();
  for (std::uint32_t i = 0; i < graph_.facts.size(); ++i) {
    const bool true_now = holds(bits, graph_.facts[i]);
    if (!is_accepted(i)) {
      h += weight_[i];
      // A next landmark: its achievers that apply now are preferred.
      if (ready(acc, i)) {
        for (std::uint32_t o : task_.achievers(graph_.facts[i])) {
          if (task_.applicable(o, bits)) preferred_.push_back(o);
        }
      }
      continue;
    }
    if (true_now) continue;
    // Accepted but false: needed again if a goal, or before an unaccepted one.
    bool again = graph_.is_goal[i] != 0;
    for (std::size_t k = 0; !again && k < children_[i].size(); ++k) again = !is_accepted(children_[i][k]);
    if (again) h += weight_[i];
  }
  std::sort(preferred_.begin(), preferred_.end());
  preferred_.erase(std::unique(preferred_.begin(), preferred_.end()), preferred_.end());
  return h >= Heuristic::kInfinity ? Heuristic::kInfinity - 1 : static_cast<int>(h);
}

HeuristicEntry lmcount_heuristic() {
  return {{.name = "lmcount",
           .description = "landmarks still to reach, each at its cheapest achiever's cost (LAMA's), with preferred "
                          "operators; path-dependent: gbfs only",
           .properties = {.path_dependent = true, .needs_ground_goal = true, .needs_grounding = true}},
          [](const GroundedTask& t, CostType c) { return std::make_unique<LandmarkCount>(t, c); }};
}

}  // namespace atomplan::planner
