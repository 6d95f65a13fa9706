// Pairs of facts that no reachable state holds together, by the h^2
// reachability fixpoint from the initial state (Haslum & Geffner, "Admissible
// heuristics for optimal planning", AIPS 2000; the mutexes of Fast Downward's
// h^2 preprocessor). A pair is reachable when the start holds both, or when an
// operator whose preconditions are pairwise reachable adds one and adds the
// other or leaves it (it is reachable with every precondition, and not
// deleted). The rest are mutexes: sound (never both true in a state the
// operators reach from the start), not complete. Negative preconditions are
// taken as met, which only keeps more pairs reachable.
//
// Used to drop partial states that no reachable state satisfies (the goal
// perimeter's regression, for one: a hand that holds two objects),
// operators that no reachable state can apply, and operators that lead only
// to dead ends (GroundedTask::ground).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "util/bits.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

class FactMutexes {
 public:
  // None known (every pair reachable).
  FactMutexes() = default;
  // The fixpoint from the packed state `initial`; none when it would take
  // more than `max_work` (operators times facts per round: large tasks).
  // `stop` ends it early with none (always sound).
  static FactMutexes compute(const GroundedTask& g, const std::uint64_t* initial, std::size_t max_work = 4'000'000,
                             const StopFlag* stop = nullptr);

  bool computed() const { return !rows_.empty(); }
  // False when two facts of the packed set `facts` are mutex (or one is
  // unreachable); true when none are known to be.
  bool consistent(const std::uint64_t* facts) const;
  bool mutex(std::uint32_t f, std::uint32_t g) const {
    return computed() && !test_bit(rows_.data() + std::size_t{f} * words_, g);
  }
  // Whether the facts of `facts` may hold together in a reachable state:
  // each is reachable and no two are mutex (true when none are known).
  bool possible(const std::vector<std::uint32_t>& facts) const {
    for (std::uint32_t f : facts) {
      for (std::uint32_t g : facts) {
        if (mutex(f, g)) return false;
      }
    }
    return true;
  }
  // The number of unordered pairs of distinct reachable facts that are mutex.
  std::size_t count() const;

  // Facts that no plan can pass through (the backward use of h^2, as in
  // Alcazar & Torralba's h^2 preprocessing, ICAPS 2015): a reachable state
  // that holds f holds no fact mutex with f, so when the delete relaxation,
  // started from every fact not mutex with f at once, reaches not all of
  // `goal`, no state holding f is on the way to the goal (parking: a car
  // moved behind itself is never clear again). Facts true in `initial` are
  // not tested. A test adds back the facts mutex with f that achievers reach
  // and stops once the goal is in; `max_work` bounds the precondition tests
  // of them all (facts not tested by then are not reported), and so does
  // `stop`. Empty when no mutexes are known.
  std::vector<std::uint32_t> dead_ends(const GroundedTask& g, const std::vector<std::uint32_t>& goal,
                                       const std::uint64_t* initial, std::size_t max_work,
                                       const StopFlag* stop = nullptr) const;

 private:
  std::size_t words_ = 0, facts_ = 0;
  // Per fact f: the facts reachable together with f (f itself when f is
  // reachable at all).
  std::vector<std::uint64_t> rows_;
};

}  // namespace atomplan::planner
