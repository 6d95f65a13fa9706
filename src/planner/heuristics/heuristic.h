// Heuristics on the grounded engine's states (delete relaxation).
//
// A Heuristic implements one compute(state): an estimate of the cost of
// reaching the goal (the operators' costs under the heuristic's cost type:
// the number of actions under CostType::kOne), or kInfinity when the goal is unreachable even with
// deletes ignored (a proven dead end). h_max and h_add are computed by one
// relaxed exploration (a Dijkstra over facts); h_FF extracts a
// relaxed plan from h_add's best supporters and reports its operators that
// apply in the state as preferred. h_max is admissible (and consistent);
// h_add and h_FF are not. All need a goal without variables.
//
// This header holds the interface; the heuristics are one a file beside it
// (blind and goalcount, relaxed: h_max/h_add/h_FF, lmcut, landmark_count),
// each with its registry entry (registry.h).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

class Heuristic {
 public:
  static constexpr int kInfinity = std::numeric_limits<int>::max();
  virtual ~Heuristic() = default;
  virtual int compute(const std::uint64_t* state) = 0;
  // Operators the last compute() recommends (h_FF, lmcount).
  const std::vector<std::uint32_t>& preferred() const { return preferred_; }
  virtual bool admissible() const = 0;
  // Estimates the distance to these goal facts from now on, instead of the
  // task's goal (for a goal agenda); false if this heuristic cannot.
  virtual bool set_goal(const std::vector<std::uint32_t>& /*facts*/) { return false; }

  // Path-dependent heuristics (lmcount) keep information per search state:
  // the search numbers its states and reports how it reached each one, then
  // asks for h by number.
  virtual bool path_dependent() const { return false; }
  virtual void on_initial(std::uint32_t /*id*/, const std::uint64_t* /*bits*/) {}
  virtual void on_reach(std::uint32_t /*parent*/, std::uint32_t /*child*/, bool /*fresh*/,
                        const std::uint64_t* /*child_bits*/) {}
  virtual int compute_for(std::uint32_t /*id*/, const std::uint64_t* bits) { return compute(bits); }
  // h of state `child`, reached from state `parent` (evaluated before, with
  // compute_for or compute_child) by operator `op`: a heuristic that keeps
  // something of each state (LM-cut: its landmarks) may start from the
  // parent's. forget(id): the search will ask for no more children of id.
  virtual int compute_child(std::uint32_t /*parent*/, std::uint32_t /*op*/, std::uint32_t child,
                            const std::uint64_t* bits) {
    return compute_for(child, bits);
  }
  virtual void forget(std::uint32_t /*id*/) {}
  // A heuristic with a long set-up (lmcount's landmarks) polls this flag in it.
  virtual void set_stop(const StopFlag* /*stop*/) {}
  virtual std::size_t bytes() const { return 0; }  // what it keeps per state

 protected:
  std::vector<std::uint32_t> preferred_;
};

// The goal as facts: those that must hold and those that must not (a
// grounded task's goal facts; or, on the lifted engine without a grounding,
// bits numbering the goal's atoms, LiftedSpace::goal_facts).
struct GoalFacts {
  std::vector<std::uint32_t> pos, neg;
};
GoalFacts goal_facts(const GroundedTask& task);

}  // namespace atomplan::planner
