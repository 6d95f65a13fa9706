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
  // Members by a fact that must hold in them (the rarest): fact f keys
  // by_fact_[fact_begin_[f] .. fact_begin_[f + 1]); `unkeyed_` have none.
  std::vector<std::uint32_t> fact_begin_, by_fact_, unkeyed_;
  std::vector<std::uint64_t> keys_;  // the facts that key some member
};

}  // namespace atomplan::planner
