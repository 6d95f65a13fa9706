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
// A breadth-first search that tests each new state against the perimeter
// instead of the goal alone stops as soon as it meets it: the first state met,
// at depth d with distance j, lies on a shortest plan, of d + j steps (a
// shorter plan's state `depth()` steps before its end would have been met at
// a smaller depth). The search expands the states closer than L - depth() - 1
// to the start instead of those closer than L - 1, L the plan's length.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/grounded.h"

namespace atomplan::planner {

class GoalPerimeter {
 public:
  // An empty perimeter (depth 0, nothing tested): for goals with variables.
  GoalPerimeter() = default;
  // Regresses the ground goal of `g` `depth` times, fewer when a level would
  // hold more than `max_members` partial states (the levels kept are whole).
  static GoalPerimeter build(const GroundedTask& g, unsigned depth, std::size_t max_members = 4096);

  unsigned depth() const { return depth_; }
  std::size_t size() const { return dist_.size(); }
  bool empty() const { return dist_.empty(); }
  // The least distance to the goal of the packed state `bits`, if at most
  // depth(), with the partial state it satisfies (`member`); -1 otherwise.
  int distance(const std::uint64_t* bits, std::uint32_t& member) const;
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

  std::size_t words_ = 1;
  unsigned depth_ = 0;
  // Per member: must-hold and must-not words (2 * words_), distance, and the
  // operator and member one step nearer the goal.
  std::vector<std::uint64_t> masks_;
  std::vector<std::uint8_t> dist_;
  std::vector<std::uint32_t> op_, next_;
  // A match tree over the members (as Fast Downward's successor generator is
  // over operators): an inner node tests one fact; its members that need the
  // fact go under `yes`, those that forbid it under `no`, the rest under
  // `either`. A leaf lists members (`first`..`last` of leaf_members_), by
  // distance, to test whole. A lookup visits `either` and the branch the
  // state takes, so it tests only the members that agree with the state on
  // every fact decided on the way.
  struct Node {
    std::uint32_t fact;  // kLeaf for a leaf
    std::uint32_t yes, no, either;  // children (kNone: no members there)
    std::uint32_t first, last;
  };
  static constexpr std::uint32_t kLeaf = 0xffffffffU, kNone = 0xffffffffU;
  std::uint32_t build_node(std::uint32_t* begin, std::uint32_t* end, std::vector<std::uint8_t>& decided);
  void lookup(std::uint32_t node, const std::uint64_t* bits, int& best, std::uint32_t& member) const;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> leaf_members_;
  std::uint32_t root_ = kNone;
  // build_node's scratch: how many members name each fact (zero between
  // calls), the facts named, the members being partitioned.
  std::vector<std::uint32_t> count_, named_, partition_;
};

}  // namespace atomplan::planner
