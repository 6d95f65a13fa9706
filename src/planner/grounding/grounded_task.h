// The grounded engine: the actions' QueryLinks ground once into operators
// over numbered facts, and the search runs on packed bit-vector states.
//
// Grounding uses the pattern matcher itself, over a relaxed (delete-free)
// reachability fixpoint: starting from the initial facts, every action is
// matched (its AbsentLink preconditions ignored) and its add effects added,
// until nothing new appears. Each grounding of the final round is an
// operator: positive preconditions, negative ones (AbsentLinks of bound
// atoms), adds and deletes, as fact numbers. Static preconditions held when
// the operator was found and are not checked again.
//
// Domains the grounding cannot express exactly (a ChoiceLink precondition,
// an AbsentLink with a variable of its own, an evaluable clause that reads
// the state) are reported by ground() as an error, and the planner keeps the
// lifted engine for them.
//
// The phases, a file each: formula.h (formulas to DNF), reachability.h (the
// relaxed fixpoint and the groundings), operators.cc (facts, operators and
// the goal), mutexes.h and pruning.cc (h^2 mutexes; operators that never
// apply or lead only to dead ends dropped), successors.cc (the successor
// index, bit masks and packed states); grounded_task.cc runs them in order.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "atomplan/result.h"
#include "atomplan/stop.h"
#include "planner/grounding/cost_type.h"
#include "planner/grounding/reachability.h"
#include "planner/task/successors.h"
#include "planner/task/task.h"

namespace atomplan::planner {

// A conditional effect, ground: when `pre` hold and `neg` do not, in the
// state before the step, `del` are deleted and `add` added.
struct CondEffect {
  std::vector<std::uint32_t> pre, neg, add, del;
};

struct Operator {
  int action = -1;
  std::vector<Handle> values;  // a value per action variable
  std::vector<std::uint32_t> pre, neg, add, del;
  int cost = 1;  // Task::search_cost of the step
  std::vector<CondEffect> cond;
};

class GroundedTask {
 public:
  // Fails (rather than running out of memory) when the actions would ground
  // into more than `max_operators` operators; the planner then stays lifted.
  static constexpr std::size_t kDefaultMaxOperators = 2'000'000;
  // `stop` ends the grounding early (an Error with `limit` set); so does
  // holding more than `memory_bytes` (the atoms made and the facts reached),
  // which is then requested as a stop for the memory. `prune`: drop the
  // operators that never apply and those that lead only to dead ends
  // (prune_operators; without, every operator of the delete relaxation).
  static Result<std::unique_ptr<GroundedTask>> ground(const Task& task,
                                                      std::size_t max_operators = kDefaultMaxOperators,
                                                      StopFlag* stop = nullptr,
                                                      std::size_t memory_bytes = std::numeric_limits<std::size_t>::max(),
                                                      bool prune = true);

  std::size_t num_facts() const { return facts_.size(); }
  // Operators dropped after grounding as never applicable (h^2 mutex preconditions).
  std::size_t pruned_operators() const { return pruned_; }
  // Operators dropped after those as leading only to dead ends (they need or
  // add a fact from which the goal cannot be reached: FactMutexes::dead_ends).
  std::size_t dead_end_operators() const { return dead_end_ops_; }
  std::size_t words() const { return words_; }
  const std::vector<Operator>& operators() const { return ops_; }
  // The operators that add fact `f`, in operator order.
  const std::vector<std::uint32_t>& achievers(std::uint32_t f) const { return achievers_[f]; }
  Handle fact(std::uint32_t id) const { return facts_[id]; }
  // Operator o's cost as counted under `type`, and every operator's.
  int cost(std::uint32_t o, CostType type) const {
    switch (type) {
      case CostType::kOne: return 1;
      case CostType::kPlusOne: return ops_[o].cost + cost_unit_;
      case CostType::kNormal: break;
    }
    return ops_[o].cost;
  }
  std::vector<int> costs(CostType type) const;
  // Whether every operator costs the same (each one 1 when the task
  // declares no costs): a search by cost is then one by length.
  bool unit_costs() const { return unit_costs_; }

  // Packed states: words() 64-bit words, bit i = fact i.
  std::vector<std::uint64_t> pack(const State& s) const;
  State unpack(const std::uint64_t* bits) const;
  bool applicable(const Operator& op, const std::uint64_t* bits) const;
  // The operators applicable in `bits`, in operator order. Each operator is
  // indexed under its rarest precondition, so only operators whose key fact
  // holds are tested.
  void applicable_operators(const std::uint64_t* bits, std::vector<std::uint32_t>& out) const;
  void apply(const Operator& op, const std::uint64_t* bits, std::uint64_t* out) const;
  // The same for operator number `o`, a word of the state at a time (the
  // searches' inner loop).
  bool applicable(std::uint32_t o, const std::uint64_t* bits) const {
    for (const WordMask* m = pre_masks_.data() + pre_begin_[o], *e = pre_masks_.data() + pre_begin_[o + 1]; m != e; ++m) {
      const std::uint64_t w = bits[m->word];
      if ((w & m->a) != m->a || (w & m->b) != 0) return false;
    }
    return true;
  }
  void apply(std::uint32_t o, const std::uint64_t* bits, std::uint64_t* out) const {
    for (std::size_t i = 0; i < words_; ++i) out[i] = bits[i];
    for (const WordMask* m = eff_masks_.data() + eff_begin_[o], *e = eff_masks_.data() + eff_begin_[o + 1]; m != e; ++m) {
      out[m->word] = (out[m->word] & ~m->b) | m->a;
    }
    if (conditional_) apply_conditional(ops_[o], bits, out);
  }
  // Some operator has conditional effects (then LM-cut, the goal perimeter
  // and symmetry reduction are not used).
  bool has_conditional_effects() const { return conditional_; }
  // The same for states of W words (W = words(), at most kDenseWords), known
  // when compiled: each operator's masks are W words each, the loops unroll.
  static constexpr std::size_t kDenseWords = 4;
  template <std::size_t W>
  bool applicable_fixed(std::uint32_t o, const std::uint64_t* bits) const {
    const std::uint64_t* m = dense_.data() + o * 4 * W;  // must hold, must not, added, deleted
    std::uint64_t fails = 0;
    for (std::size_t i = 0; i < W; ++i) fails |= ((bits[i] & m[i]) ^ m[i]) | (bits[i] & m[W + i]);
    return fails == 0;
  }
  template <std::size_t W>
  void apply_fixed(std::uint32_t o, const std::uint64_t* bits, std::uint64_t* out) const {
    const std::uint64_t* m = dense_.data() + o * 4 * W + 2 * W;
    for (std::size_t i = 0; i < W; ++i) out[i] = (bits[i] & ~m[W + i]) | m[i];
    if (conditional_) apply_conditional(ops_[o], bits, out);
  }
  template <std::size_t W>
  void applicable_operators_fixed(const std::uint64_t* bits, std::vector<std::uint32_t>& out) const;
  // The goal test; falls back on the matcher for goals with variables.
  bool is_goal(const std::uint64_t* bits);
  // False when some fact the goal needs can never hold.
  bool goal_reachable() const { return goal_reachable_; }
  // The goal's facts that can never hold (some may be unknown: a goal that
  // contradicts itself).
  const std::vector<Handle>& unreachable_goal() const { return unreachable_goal_; }
  // A goal without variables: facts that must hold (goal_facts) and must not.
  bool goal_is_ground() const { return goal_is_ground_; }
  const std::vector<std::uint32_t>& goal_facts() const { return goal_pos_; }
  const std::vector<std::uint32_t>& goal_negative_facts() const { return goal_neg_; }
  // Whether fact f holds in the packed state `bits`.
  static bool holds(const std::uint64_t* bits, std::uint32_t f) { return (bits[f / 64] >> (f % 64)) & 1U; }

 private:
  explicit GroundedTask(const Task& task) {
    if (!task.goal.is_ground()) lifted_ = std::make_unique<LiftedSuccessorGenerator>(task);
  }

  std::unique_ptr<LiftedSuccessorGenerator> lifted_;  // only for a goal that is a pattern with variables
  std::vector<Handle> facts_;
  absl::flat_hash_map<Handle, std::uint32_t> fact_id_;
  std::size_t words_ = 1;
  std::vector<Operator> ops_;
  // Fact f keys operators key_ops_[key_begin_[f] .. key_begin_[f + 1]).
  std::vector<std::uint32_t> key_begin_, key_ops_;
  // Per operator, by state word: preconditions (a: must hold, b: must not)
  // and effects (a: added, b: deleted; an added fact wins).
  struct WordMask {
    std::uint64_t a = 0, b = 0;
    std::uint32_t word = 0;
  };
  std::vector<WordMask> pre_masks_, eff_masks_;
  std::vector<std::uint32_t> pre_begin_, eff_begin_;
  // With at most kDenseWords words: per operator 4 rows of words() words.
  std::vector<std::uint64_t> dense_;
  // The facts that key some operator (words() words).
  std::vector<std::uint64_t> keys_;
  void build_masks();
  // The conditional effects of `op` that hold in `bits`, onto `out` (which
  // has its unconditional effects; an add wins over a delete).
  void apply_conditional(const Operator& op, const std::uint64_t* bits, std::uint64_t* out) const;
  bool conditional_ = false;
  // The phases of ground() after the grounder's (grounded.cc).
  void number_facts(const absl::flat_hash_set<Handle>& reached);
  Status make_operators(const Task& task, const std::vector<std::vector<std::vector<Handle>>>& groundings,
                        const CondGroundings& conditional, std::size_t total,
                        const absl::flat_hash_set<Handle>& statics,
                        const std::function<std::optional<Error>(const Action&)>& budget);
  void build_index();
  // Drops the operators whose preconditions are h^2 mutex (before build_index).
  void prune_operators(const Task& task, const StopFlag* stop);
  static constexpr std::size_t kPruneWork = 400'000'000;      // operators times facts
  static constexpr std::size_t kPruneBytes = std::size_t{64} << 20;  // the pairs' table
  std::size_t pruned_ = 0;
  std::size_t dead_end_ops_ = 0;
  void set_goal(const Task& task, const query::Pattern& goal, const absl::flat_hash_set<Handle>& statics);
  std::vector<std::vector<std::uint32_t>> achievers_;   // fact -> operators adding it
  std::vector<std::uint32_t> keyless_;                   // operators with no precondition
  bool goal_is_ground_ = false;
  bool goal_reachable_ = true;
  std::vector<Handle> unreachable_goal_;
  bool unit_costs_ = true;
  int cost_unit_ = 1;  // the task's cost_scale: 1 in search costs
  std::vector<std::uint32_t> goal_pos_, goal_neg_;
};

}  // namespace atomplan::planner
