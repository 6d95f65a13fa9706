// Fact landmarks (as LAMA's, Richter & Westphal 2010, found by
// back-chaining); the landmark-count heuristic that counts them is
// heuristics/landmark_count.h.
//
// A landmark is a fact that every plan makes true at some point. The goals
// are landmarks; for a landmark L, the operators that can achieve it first
// are those whose preconditions are reachable in the delete relaxation
// without L; the preconditions they all share are landmarks too, ordered
// (greedy-necessarily) before L. Found once, with one relaxed exploration
// per landmark.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

struct LandmarkGraph {
  std::vector<std::uint32_t> facts;                 // landmark i is facts[i]
  std::vector<std::vector<std::uint32_t>> parents;  // landmarks ordered before i
  std::vector<char> is_goal;

  // Landmarks of reaching the goal from `init`. A landmark costs a relaxed
  // reachability over every operator; a `stop` ends the search for more (the
  // landmarks found so far are landmarks still; some orderings may be missing).
  static LandmarkGraph find(const GroundedTask& task, const std::uint64_t* init, const StopFlag* stop = nullptr);
};

}  // namespace atomplan::planner
