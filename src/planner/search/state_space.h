// StateSpace: what the heuristic searches (best_first.h, hill_climbing.h,
// anytime.h) see of an engine, so that each of them runs on the grounded
// engine, on the lifted one, and on a toy model in a test.
//
// States are numbered from 0 (the start) in the order they are stored.
// Operators are numbers too, shared with the heuristics: a heuristic's
// preferred operators are numbers of the space's operators. A successor is
// made in a pending slot (generate), tested (pending_is_goal) and then
// stored or found (insert_pending), so that a search that only looks at a
// successor stores nothing. facts(id) is what a heuristic reads of a state:
// bit f set when fact f of the heuristics' task holds.
//
//   GroundedSpace: packed states of a GroundedTask (its facts and operators),
//     merged by symmetry when given; the grounded engine.
//   LiftedSpace: states as fact lists, successors by the pattern matcher
//     running each action's QueryLink on the state (the lifted engine); its
//     operators are numbered as the grounded task's (the heuristics' task)
//     when there is one, and facts() is the state in that task's facts;
//     without one, facts() holds the goal's atoms alone (GoalFacts), for the
//     heuristics that need no more (blind, goalcount).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <absl/container/flat_hash_map.h>

#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/heuristic.h"
#include "planner/search/packed_states.h"
#include "planner/search/state_registry.h"
#include "planner/task/successors.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/task.h"
#include "util/chunked_vector.h"

namespace atomplan::planner {

class StateSpace {
 public:
  virtual ~StateSpace() = default;
  // Stores the start state as state 0 (the first call; later ones do nothing).
  virtual void start() = 0;
  // False when it is known before searching that no goal can be reached.
  virtual bool goal_reachable() const { return true; }
  virtual std::size_t size() const = 0;
  // facts(id) is words() 64-bit words; the pointer stays valid while the space lives.
  virtual std::size_t words() const = 0;
  virtual const std::uint64_t* facts(std::uint32_t id) = 0;
  virtual bool is_goal(std::uint32_t id) = 0;
  // The operators applicable in state `id`, in a fixed order.
  virtual void applicable(std::uint32_t id, std::vector<std::uint32_t>& out) = 0;
  // The state `op` leads to from state `id`, into the pending slot.
  virtual void generate(std::uint32_t id, std::uint32_t op) = 0;
  virtual bool pending_is_goal() = 0;
  // The pending state's number, and whether it is new (a new state gets
  // `parent` and `op` as the way it was first reached).
  virtual std::pair<std::uint32_t, bool> insert_pending(std::uint32_t parent, std::uint32_t op) = 0;
  virtual std::uint32_t parent(std::uint32_t id) const = 0;
  virtual void set_parent(std::uint32_t id, std::uint32_t parent, std::uint32_t op) = 0;
  // The plan steps from state 0 to state `id`.
  virtual std::vector<Transition> path(std::uint32_t id) const = 0;
  // What operator `op` costs under `type` (GroundedTask::cost; in a model
  // without costs, 1 a step).
  virtual int cost(std::uint32_t /*op*/, CostType type) const { return type == CostType::kPlusOne ? 2 : 1; }
  // A new space of the same kind whose start is state `id` of this one.
  virtual std::unique_ptr<StateSpace> fork(std::uint32_t id) = 0;
  virtual std::size_t bytes() const = 0;
};

class GroundedSpace : public StateSpace {
 public:
  // `start`: a packed state of `task` (empty: the task's initial state).
  GroundedSpace(const Task& task, GroundedTask& grounded, const ObjectSymmetries* symmetries = nullptr,
                std::vector<std::uint64_t> start = {});
  void start() override;
  bool goal_reachable() const override { return gt_.goal_reachable(); }
  std::size_t size() const override { return states_.size(); }
  std::size_t words() const override { return gt_.words(); }
  const std::uint64_t* facts(std::uint32_t id) override { return states_.bits(id); }
  bool is_goal(std::uint32_t id) override { return gt_.is_goal(states_.bits(id)); }
  void applicable(std::uint32_t id, std::vector<std::uint32_t>& out) override {
    gt_.applicable_operators(states_.bits(id), out);
  }
  void generate(std::uint32_t id, std::uint32_t op) override { gt_.apply(op, states_.bits(id), states_.scratch()); }
  bool pending_is_goal() override { return gt_.is_goal(states_.scratch()); }
  std::pair<std::uint32_t, bool> insert_pending(std::uint32_t parent, std::uint32_t op) override {
    return states_.insert(parent, op);
  }
  std::uint32_t parent(std::uint32_t id) const override { return states_.parent(id); }
  void set_parent(std::uint32_t id, std::uint32_t parent, std::uint32_t op) override {
    states_.set_parent(id, parent, op);
  }
  // With symmetries, a state reached again by a path of its own (set_parent)
  // keeps the facts it was first stored with, which that path need not
  // reach: only a state symmetric to them. The steps are then replayed from
  // the start and each one that does not lead to the next state's canonical
  // form is replaced by an applicable operator that does (symmetric states
  // have symmetric successors), so the plan is a real path.
  std::vector<Transition> path(std::uint32_t id) const override;
  int cost(std::uint32_t op, CostType type) const override { return gt_.cost(op, type); }
  std::unique_ptr<StateSpace> fork(std::uint32_t id) override;
  std::size_t bytes() const override { return states_.bytes(); }

 private:
  const Task& task_;
  GroundedTask& gt_;
  const ObjectSymmetries* symmetries_;
  std::vector<std::uint64_t> start_;
  PackedStates states_;
};

class LiftedSpace : public StateSpace {
 public:
  // `relaxed`: the heuristics' task (may be null). `start`: none for the
  // task's initial state.
  LiftedSpace(const Task& task, LiftedSuccessorGenerator& generator, const GroundedTask* relaxed,
              std::optional<State> start = std::nullopt);
  // The layout of facts() without a grounded task: the goal's atoms that
  // must hold (goal_atoms' `pos`), then those that must not (`neg`).
  static GoalFacts goal_facts(const Task& task);
  static void goal_atoms(const Task& task, std::vector<Handle>& pos, std::vector<Handle>& neg);
  void start() override;
  bool goal_reachable() const override { return relaxed_ == nullptr || relaxed_->goal_reachable(); }
  std::size_t size() const override { return states_.size(); }
  std::size_t words() const override { return words_; }
  const std::uint64_t* facts(std::uint32_t id) override { return facts_[id]; }
  bool is_goal(std::uint32_t id) override { return gen_.is_goal(states_.get(id)); }
  void applicable(std::uint32_t id, std::vector<std::uint32_t>& out) override;
  void generate(std::uint32_t id, std::uint32_t op) override;
  bool pending_is_goal() override { return gen_.is_goal(pending_); }
  std::pair<std::uint32_t, bool> insert_pending(std::uint32_t parent, std::uint32_t op) override;
  std::uint32_t parent(std::uint32_t id) const override { return links_[id].first; }
  void set_parent(std::uint32_t id, std::uint32_t parent, std::uint32_t op) override { links_[id] = {parent, op}; }
  std::vector<Transition> path(std::uint32_t id) const override;
  int cost(std::uint32_t op, CostType type) const override;
  std::unique_ptr<StateSpace> fork(std::uint32_t id) override;
  std::size_t bytes() const override;
  // Transitions the matcher found that the heuristics' task has no operator
  // for (numbered after its operators); 0 when the grounding is exact.
  std::size_t unmatched_operators() const { return ops_->extra.size(); }

 private:
  // The operators by number, shared by a space and its forks: the relaxed
  // task's, then any other transition met.
  struct Operators {
    absl::flat_hash_map<std::pair<int, std::vector<Handle>>, std::uint32_t> id;
    std::size_t base = 0;
    std::vector<Transition> extra;
  };
  LiftedSpace(const Task& task, LiftedSuccessorGenerator& generator, const GroundedTask* relaxed,
              std::optional<State> start, std::shared_ptr<Operators> ops);
  std::uint32_t number(const Transition& t);
  Transition transition(std::uint32_t op) const;
  void store_facts(const State& s);

  const Task& task_;
  LiftedSuccessorGenerator& gen_;
  const GroundedTask* relaxed_;
  std::optional<State> start_;
  std::shared_ptr<Operators> ops_;
  std::vector<Handle> goal_pos_, goal_neg_;  // without a relaxed task
  std::size_t words_ = 1;
  StateRegistry states_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> links_;  // per state: parent, operator
  ChunkedVector<std::uint64_t, 12> facts_;
  // The last state expanded, its transitions' numbers and successors.
  std::uint32_t expanded_ = UINT32_MAX;
  std::vector<Transition> transitions_;
  std::vector<State> successors_;
  std::vector<std::uint32_t> expanded_ops_;
  std::size_t next_ = 0;  // the successor generate() expects next
  State pending_;
};

}  // namespace atomplan::planner
