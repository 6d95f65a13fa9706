// FF's goal agenda (Koehler & Hoffmann, JAIR 2000): the goal facts split
// into an ordered list of entries, so that a search can plan for the first
// entry, then for the first two, and so on, each from where the last ended.
//
// The orderings are approximations of "reasonable" ones, from the operators
// alone: goal B comes before goal A when achieving B needs a fact that
// achieving A makes false — some fact needed by every way of reaching B (its
// achievers' shared preconditions, back-chained) that every achiever of A
// deletes (blocks world: on(b, c) before on(a, b), since reaching on(b, c)
// needs b clear, which stacking a on b ends); and A before B when every
// achiever of A deletes B itself. Cycles are merged into one entry; the
// entries are the layers of the ordering (an entry's goals come after some
// goal of the entry before it). Orderings only guide: the last entry is the
// whole goal, so a plan for it is a plan for the task whatever the order.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/landmarks/landmark_graph.h"

namespace atomplan::planner {

// The orderings between goal facts: (b, a) for "b before a".
std::vector<std::pair<std::uint32_t, std::uint32_t>> goal_orderings(const GroundedTask& task);

// The same orderings, and also those of `others` (facts that every plan makes
// true at some point: landmarks) before goals, by the first rule. Given the
// landmark graph of a start state, what one of `others` needs takes in its
// landmark ancestors too, which follow that state: blocks world, where the
// bottom block z of a goal tower sits on w, and w is to move, needs clear(w),
// for which z must be taken off w first (clear(z), then holding(z)): clear(w)
// comes before the goal on(y, z), which ends clear(z).
std::vector<std::pair<std::uint32_t, std::uint32_t>> reasonable_orderings(const GroundedTask& task,
                                                                          const std::vector<std::uint32_t>& others,
                                                                          const LandmarkGraph* landmarks = nullptr);

// The entries, each a sorted list of goal facts; empty for a goal with
// variables, one entry when nothing is ordered.
std::vector<std::vector<std::uint32_t>> goal_agenda(const GroundedTask& task);

// A goal agenda with landmarks: entry k's goals, to hold from entry k on,
// and its landmarks, each to be reached once during entry k (and free to be
// undone after): those that a reasonable ordering puts before a goal of a
// later entry. Without such orderings, goal_agenda()'s entries and no
// landmarks.
struct Agenda {
  std::vector<std::vector<std::uint32_t>> goals, landmarks;
};
Agenda landmark_agenda(const GroundedTask& task, const LandmarkGraph& landmarks, const std::uint64_t* start);

}  // namespace atomplan::planner
