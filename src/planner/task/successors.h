// Successor generation: the component the search asks for a state's
// successors (as Powerlifted does), so that the lifted generator below -- the
// pattern matcher executing each action's QueryLink on the state -- and a
// grounded one can be swapped and compared.
#pragma once

#include <memory>
#include <vector>

#include "atomplan/stop.h"
#include "planner/task/state_view.h"
#include "query/matcher.h"
#include "planner/task/task.h"

namespace atomplan::planner {

class SuccessorGenerator {
 public:
  virtual ~SuccessorGenerator() = default;
  // Appends each applicable transition and the state it leads to.
  virtual void expand(const State& s, std::vector<Transition>& transitions, std::vector<State>& next) = 0;
  virtual bool is_goal(const State& s) = 0;
  // The state after `t` (its preconditions are not checked; conditional
  // effects are matched on `s`).
  virtual State apply(const State& s, const Transition& t) = 0;
};

class LiftedSuccessorGenerator : public SuccessorGenerator {
 public:
  explicit LiftedSuccessorGenerator(const Task& task);
  void expand(const State& s, std::vector<Transition>& transitions, std::vector<State>& next) override;
  bool is_goal(const State& s) override;
  State apply(const State& s, const Transition& t) override;
  // Groundings of one action on a state, with `prebound` values fixed
  // ("with parameters" mode when given, "without parameters" when empty).
  std::vector<std::vector<Handle>> groundings(const State& s, int action, const std::vector<Handle>& prebound = {});
  // Makes the structure inside a fluent made elsewhere (e.g. by grounding) visible.
  void add_structure(Handle fluent) { view_.add_structure(fluent); }
  // The call's limits inside one expansion (a state of millions of
  // groundings): `stop` is polled as they come, and one expansion holding
  // more than `max_bytes` requests a stop for memory. A stopped expansion
  // gives the successors found so far; the search sees the stop.
  void set_limits(const StopFlag* stop, std::size_t max_bytes) {
    stop_ = stop;
    max_bytes_ = max_bytes;
  }

 private:
  const Task& task_;
  StateView view_;
  std::vector<query::Matcher> actions_;  // one reusable search per action
  std::vector<std::vector<query::Matcher>> conditional_;  // per action: one per conditional effect
  std::vector<Handle> adds_;
  query::Matcher goal_;
  std::vector<Handle> scratch_;
  const StopFlag* stop_ = nullptr;
  std::size_t max_bytes_ = 0;
};

}  // namespace atomplan::planner
