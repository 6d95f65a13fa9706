// The goal's perimeter: the partial states from which the goal is reached in
// exactly j <= depth() steps, found by regressing the goal through the
// operators (Dillenburg & Nelson, "Perimeter search", Artificial
// Intelligence 65, 1994; Manzini's BIDA*, 1995).
//
// A partial state is facts that must hold and facts that must not. Regressing
// one through operator o, which adds one of its facts or deletes one that
// must not hold, and neither deletes a fact that must hold nor adds one that
// must not: o's preconditions, and the rest of the partial state. Every
// suffix of a shortest plan regresses that way (an operator that does neither
// could be left out), so the least j whose partial states a state satisfies is
// its distance to the goal whenever that distance is at most depth().
//
// The perimeter grows a level at a time (deepen()). A breadth-first search
// that meets it (Dillenburg & Nelson's perimeter search, grown as in a
// bidirectional breadth-first search) keeps this invariant: when no state of
// depth <= d has met it and it is K levels deep, every plan is longer than
// d + K. So a state of depth d + 1 can only meet the deepest level (anything
// nearer would be a plan of d + K steps or fewer), and meeting it gives a
// shortest plan, of d + 1 + K steps; after a deepening, the states of depth d
// are tested against the new level, and a meet is a shortest plan of
// d + K + 1 steps. Both hold because a state at distance exactly j satisfies
// a partial state of level j (a shortest plan's suffix regresses to one, and
// nothing nearer) that no mutex rules out (it is reachable).
#pragma once

#include <cstdint>
#include <vector>

#include <absl/container/flat_hash_set.h>

#include "planner/grounding/grounded_task.h"
#include "planner/grounding/mutexes.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

class GoalPerimeter {
 public:
  // Nothing: no ground goal to regress (a goal with variables).
  GoalPerimeter() = default;
  // Level 0, the goal (when it has no variables: otherwise empty()). With
  // `mutexes`, a partial state that asks for two mutex facts is dropped:
  // no reachable state satisfies it, nor anything regressed from it.
  static GoalPerimeter start(const GroundedTask& g, FactMutexes mutexes = {});
  // start() and deepen() `depth` times, or until one fails.
  static GoalPerimeter build(const GroundedTask& g, unsigned depth, std::size_t max_members = 4096,
                             FactMutexes mutexes = {});

  // Regresses the deepest level one step into a new one. False, and nothing
  // changes, when the new level would be empty (every partial state is
  // known: the regression is exhausted) or hold more than `max_members`;
  // after that it stays false.
  // A stop request (`stop`) ends it the same way.
  bool deepen(std::size_t max_members = 4096, const StopFlag* stop = nullptr);
  bool can_deepen() const { return !empty() && !stopped_; }

  unsigned depth() const { return depth_; }
  std::size_t size() const { return dist_.size(); }
  bool empty() const { return dist_.empty(); }
  // About the memory it holds.
  std::size_t bytes() const {
    return masks_.capacity() * 8 + known_.size() * (2 * words_ * 8 + 40) +
           nodes_.capacity() * sizeof(Node) + (op_.capacity() + next_.capacity() + leaf_members_.capacity()) * 4;
  }
  // The partial states of the deepest level.
  std::size_t deepest_size() const { return dist_.size() - level_begin_.back(); }

  // The least distance to the goal of the packed state `bits`, if at most
  // depth(), with the partial state it satisfies (`member`); -1 otherwise.
  int distance(const std::uint64_t* bits, std::uint32_t& member) const;
  // Whether `bits` satisfies a partial state of the deepest level (`member`).
  bool meets_deepest(const std::uint64_t* bits, std::uint32_t& member) const {
    int best = -1;
    lookup(roots_.back(), bits, best, member);
    return best >= 0;
  }
  // The operators that take a state satisfying `member` to the goal, in order.
  std::vector<std::uint32_t> path_to_goal(std::uint32_t member) const;

 private:
  bool satisfies(const std::uint64_t* bits, std::uint32_t m) const {
    const std::uint64_t* pos = masks_.data() + std::size_t{m} * 2 * words_;
    const std::uint64_t* neg = pos + words_;
    std::uint64_t fails = 0;
    for (std::size_t w = 0; w < words_; ++w) fails |= ((bits[w] & pos[w]) ^ pos[w]) | (bits[w] & neg[w]);
    return fails == 0;
  }
  // Adds the partial state `next` (must-hold then must-not words) at the
  // level being built, reached from member `from` by operator `o`, unless it
  // is known or a mutex rules it out.
  bool add(const std::vector<std::uint64_t>& next, std::uint32_t from, std::uint32_t o);

  const GroundedTask* g_ = nullptr;
  FactMutexes mutexes_;
  std::size_t words_ = 1;
  unsigned depth_ = 0;
  bool stopped_ = false;
  // Per member: must-hold and must-not words (2 * words_), distance, and the
  // operator and member one step nearer the goal. Level j holds the members
  // level_begin_[j] ..; `known_` all of them.
  std::vector<std::uint64_t> masks_;
  std::vector<std::uint8_t> dist_;
  std::vector<std::uint32_t> op_, next_, level_begin_;
  absl::flat_hash_set<std::vector<std::uint64_t>> known_;
  // Per fact, the operators that delete it.
  std::vector<std::vector<std::uint32_t>> deleters_;
  // A match tree per level (as Fast Downward's successor generator is over
  // operators): an inner node tests one fact; its members that need the
  // fact go under `yes`, those that forbid it under `no`, the rest under
  // `either`. A leaf lists members (`first`..`last` of leaf_members_), to
  // test whole. A lookup visits `either` and the branch the state takes, so
  // it tests only the members that agree with the state on every fact
  // decided on the way.
  struct Node {
    std::uint32_t fact;             // kLeaf for a leaf
    std::uint32_t yes, no, either;  // children (kNone: no members there)
    std::uint32_t first, last;
  };
  static constexpr std::uint32_t kLeaf = 0xffffffffU, kNone = 0xffffffffU;
  std::uint32_t build_node(std::uint32_t* begin, std::uint32_t* end, std::vector<std::uint8_t>& decided);
  void lookup(std::uint32_t node, const std::uint64_t* bits, int& best, std::uint32_t& member) const;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> leaf_members_, roots_;
  // build_node's scratch: how many members name each fact (zero between
  // calls), the facts named, the members being partitioned.
  std::vector<std::uint32_t> count_, named_, partition_;
};

}  // namespace atomplan::planner
