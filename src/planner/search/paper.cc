#include "planner/search/paper.h"
#include "planner/search/registry.h"

#include <algorithm>

#include "query/executor.h"
#include "query/matcher.h"

namespace atomplan::planner {

namespace types = atomspace::types;


PaperSearch::PaperSearch(const Task& task, LiftedSuccessorGenerator& gen, SearchLimits limits)
    : SearchAlgorithm(task, limits), lifted_(gen) {
  // The root node: the knowledge base with only its facts visible (the
  // actions' and the goal's own atoms hidden, so that no query matches them).
  base_ = AtomSpace::make_frame(task.kb);
  std::vector<char> keep(task.kb->table().size(), 0);
  auto mark = [&](auto&& self, Handle h) -> void {
    if (keep[h.id]) return;
    keep[h.id] = 1;
    for (Handle o : task.kb->outgoing(h)) self(self, o);
  };
  for (Handle f : task.static_facts) mark(mark, f);
  for (Handle f : task.initial) mark(mark, f);
  std::vector<Handle> all = task.kb->atoms();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (!keep[it->id]) base_->remove(*it, true);
  }
  nodes_.push_back(Node{-1, -1, 0, 0, static_cast<std::uint32_t>(task.initial.size())});
  fluents_ = task.initial;
}

std::size_t PaperSearch::memory_bytes() const {
  return nodes_.capacity() * sizeof(Node) + (values_.capacity() + fluents_.capacity()) * sizeof(Handle);
}

void PaperSearch::hold_successor(AtomSpace& frame, const State& before, const State& after) {
  // The child space holds the step's successor as every search and the
  // validator compute it (LiftedSuccessorGenerator::apply: deletes before
  // adds, every condition read in the state before the step), not the
  // rewrite terms instantiated one after another.
  std::vector<Handle> gone, made;
  std::set_difference(before.begin(), before.end(), after.begin(), after.end(), std::back_inserter(gone));
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(made));
  for (Handle h : gone) frame.remove(h, true);
  for (Handle h : made) frame.add(h);
}

std::shared_ptr<AtomSpace> PaperSearch::frame_of(std::size_t node) {
  // Rebuilt along the branch (a chain of child spaces, one per action), so
  // that stored nodes need not keep their spaces.
  std::vector<std::size_t> branch;
  for (auto n = static_cast<std::int32_t>(node); n > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    branch.push_back(static_cast<std::size_t>(n));
  }
  std::shared_ptr<AtomSpace> frame = base_;
  for (auto it = branch.rbegin(); it != branch.rend(); ++it) {
    const Node& nd = nodes_[*it];
    auto child = AtomSpace::make_frame(frame);
    hold_successor(*child, fluents_of(static_cast<std::size_t>(nd.parent)), fluents_of(*it));
    frame = child;
  }
  return frame;
}

State PaperSearch::fluents_of(std::size_t node) const {
  const Node& nd = nodes_[node];
  return State(fluents_.begin() + nd.fluents_begin, fluents_.begin() + nd.fluents_end);
}

bool PaperSearch::repeats_branch(const State& s, std::int32_t parent) const {
  for (std::int32_t n = parent; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    const Node& nd = nodes_[static_cast<std::size_t>(n)];
    if (nd.fluents_end - nd.fluents_begin == s.size() &&
        std::equal(s.begin(), s.end(), fluents_.begin() + nd.fluents_begin)) {
      return true;
    }
  }
  return false;
}

SearchStatus PaperSearch::step() {
  if (next_ == 0 && stats_.expanded == 0 && lifted_.is_goal(task_.initial)) return SearchStatus::kSolved;
  if (next_ >= nodes_.size()) return SearchStatus::kUnsolvable;
  const std::size_t id = next_++;
  std::shared_ptr<AtomSpace> frame = frame_of(id);
  const Node node = nodes_[id];
  const State fluents = fluents_of(id);
  ++stats_.expanded;

  std::vector<int> allowed;
  if (node.action >= 0 && !task_.actions[static_cast<std::size_t>(node.action)].successors.empty()) {
    allowed = task_.actions[static_cast<std::size_t>(node.action)].successors;
  } else {
    for (std::size_t a = 0; a < task_.actions.size(); ++a) allowed.push_back(static_cast<int>(a));
  }
  for (int ai : allowed) {
    const Action& a = task_.actions[static_cast<std::size_t>(ai)];
    // A temporary node: the action executed "without parameters"; its
    // groundings name the objects the action applies to.
    auto temporary = AtomSpace::make_frame(frame);
    std::vector<query::Grounding> objects = query::find_groundings(*temporary, a.pattern);
    for (const query::Grounding& g : objects) {
      for (Handle rw : a.rewrites) query::instantiate(*temporary, a.pattern, g, rw);
    }
    for (const query::Grounding& g : objects) {
      ++stats_.generated;
      State next = lifted_.apply(fluents, Transition{ai, g.values});
      if (repeats_branch(next, static_cast<std::int32_t>(id))) continue;
      auto child = AtomSpace::make_frame(frame);
      hold_successor(*child, fluents, next);
      nodes_.push_back(Node{static_cast<std::int32_t>(id), ai, static_cast<std::uint32_t>(values_.size()),
                            static_cast<std::uint32_t>(fluents_.size()),
                            static_cast<std::uint32_t>(fluents_.size() + next.size())});
      values_.insert(values_.end(), g.values.begin(), g.values.end());
      fluents_.insert(fluents_.end(), next.begin(), next.end());
      ++stats_.states;
      if (query::satisfiable(*child, task_.goal)) {
        for (auto n = static_cast<std::int32_t>(nodes_.size() - 1); n > 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
          const Node& nd = nodes_[static_cast<std::size_t>(n)];
          const auto nv = task_.actions[static_cast<std::size_t>(nd.action)].pattern.variables().size();
          plan_.push_back(Transition{nd.action, std::vector<Handle>(values_.begin() + nd.values_begin,
                                                                    values_.begin() + nd.values_begin + static_cast<long>(nv))});
        }
        std::reverse(plan_.begin(), plan_.end());
        return SearchStatus::kSolved;
      }
    }
  }
  return SearchStatus::kInProgress;
}

SearchEntry paper_search() {
  return {{.name = "paper",
           .syntax = "paper",
           .description = "the tree search of Thiella et al. 2021, section 3, as written (lifted engine)",
           .properties = {.optimal = true, .lifted_only = true, .counts_iterations = true}},
          [](const SearchSpec&, const SearchContext& c) -> Result<std::unique_ptr<SearchAlgorithm>> {
            if (c.lifted == nullptr) return Error{"paper runs on the lifted engine"};
            return std::unique_ptr<SearchAlgorithm>(std::make_unique<PaperSearch>(c.task, *c.lifted, c.limits));
          }};
}

}  // namespace atomplan::planner
