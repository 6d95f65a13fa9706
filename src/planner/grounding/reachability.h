// The grounding's first two phases: the facts the delete-relaxed fixpoint
// reaches from the initial state (every action matched by the pattern
// matcher, its AbsentLink preconditions and formulas left out, its adds
// added, until nothing new appears), then every action's groundings over
// them. The budget (the operator count, the memory held, the stop flag) is
// shared with the operators' construction (grounded_task.h).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <absl/container/flat_hash_set.h>
#include <absl/functional/function_ref.h>

#include "atomplan/result.h"
#include "atomplan/stop.h"
#include "planner/task/state_view.h"
#include "planner/task/task.h"
#include "query/matcher.h"

namespace atomplan::planner {

// Per action, per grounding: its conditional effects' groundings (the
// effect's index, its pattern's values).
using CondGroundings = std::vector<std::vector<std::vector<std::pair<int, std::vector<Handle>>>>>;

// Whether the grounding expresses an action exactly: no ChoiceLink or
// AlwaysLink in its precondition or its effects' conditions (the planner
// keeps the lifted engine for such a domain).
Status grounding_supports(const Action& a);

class Grounder {
 public:
  Grounder(const Task& task, std::size_t max_operators, StopFlag* stop, std::size_t memory_bytes);

  // The delete-relaxed fixpoint, semi-naive: after a first full match of
  // every action, only groundings that use a newly reached fact are looked
  // for, by matching "with parameters" from each new fact (a tower of n
  // blocks takes n rounds, each of which would otherwise match everything).
  Status reach();

  // The operators' groundings: one full match per action on the reached
  // facts (the order of the groundings is the matcher's).
  Status collect();
  const CondGroundings& conditional() const { return conditional_; }

  const absl::flat_hash_set<Handle>& reached() const { return reached_; }
  const std::vector<std::vector<std::vector<Handle>>>& groundings() const { return groundings_; }
  std::size_t total() const { return total_; }

  // Every 1024 calls: a stop request, and the memory held; ended_ says
  // which ended the grounding.
  bool out_of_budget();
  // Why the grounding ended early: a limit (Error::limit) or too many operators.
  Error limit_error(const Action& a, const std::string& count = "more") const;

 private:
  bool run(std::size_t ai, std::span<const Handle> prebound);
  // The relaxed groundings of action ai's conditional effects for its
  // grounding `values`, each given to `f` (effect index, values); false
  // when `f` asks to stop.
  using EffectSink = absl::FunctionRef<bool(int, const std::vector<Handle>&)>;
  bool effects(std::size_t ai, const std::vector<Handle>& values, EffectSink f);
  void show(const std::vector<Handle>& facts);

  const Task& task_;
  std::size_t max_operators_;
  StopFlag* stop_;
  std::size_t memory_bytes_;
  std::vector<query::Pattern> relaxed_;
  std::vector<query::Matcher> matchers_;
  std::vector<std::vector<query::Pattern>> cond_relaxed_;   // per action, per conditional effect
  std::vector<std::vector<query::Matcher>> cond_matchers_;  // on cond_relaxed_
  CondGroundings conditional_;
  StateView view_;
  absl::flat_hash_set<Handle> reached_;
  std::vector<Handle> delta_, next_;
  std::vector<std::vector<std::vector<Handle>>> groundings_;
  std::size_t found_ = 0;  // groundings met in the fixpoint (with repeats), against runaway grounding
  std::size_t total_ = 0;  // the operators' groundings, kept
  std::size_t polls_ = 0;
  StopReason ended_ = StopReason::kNone;
};


}  // namespace atomplan::planner
