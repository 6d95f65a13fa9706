// HillClimbing: FF's enforced hill-climbing over a goal agenda, on any
// StateSpace.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

#include "planner/landmarks/goal_agenda.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/heuristic.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_space.h"
#include "planner/analysis/symmetry.h"

namespace atomplan::planner {

// Enforced hill-climbing (Hoffmann & Nebel's FF): from the current state, a
// breadth-first search over the heuristic's preferred ("helpful") operators
// until a state with a lower h appears, which becomes the current state;
// its path joins the plan. A phase that runs dry retries with every
// operator. When that fails too, or a phase exceeds its budget of
// expansions (a wide plateau), the given complete search (a greedy
// best-first search) takes over from the initial state: complete, fast where
// h_FF guides well, and with short plans. The climb takes at most a third of
// the time limit.
//
// A phase's states live in a space forked from the current state (the
// space given holds the start alone). The goal agenda's goals and landmarks
// are facts of the heuristics' task (facts() of the space).
class HillClimbing : public SearchAlgorithm {
 public:
  HillClimbing(const Task& task, std::unique_ptr<StateSpace> space, SearchLimits limits,
               std::unique_ptr<Heuristic> h, std::unique_ptr<SearchAlgorithm> fallback);
  // On the grounded engine (a GroundedSpace of `grounded`).
  HillClimbing(const Task& task, GroundedTask& grounded, SearchLimits limits, std::unique_ptr<Heuristic> h,
               std::unique_ptr<SearchAlgorithm> fallback, const ObjectSymmetries* symmetries = nullptr);
  bool fell_back() const { return falling_back_; }
  // Climb towards the first entry of a goal agenda (goal_agenda.h), then
  // the first two, and so on; ignored if the heuristic cannot take goals.
  void set_agenda(std::vector<std::vector<std::uint32_t>> agenda);
  // The same, where an entry also names landmarks: the climb aims at them
  // with the entry's goals, and a state that reaches one of them is a step
  // forward (the landmark is then dropped from the aim).
  void set_agenda(Agenda agenda);
  std::size_t agenda_entries() const { return agenda_.size(); }
  // How long the climb may take before the complete fallback: on a wide
  // plateau at most plateau_seconds (and two thirds of the time limit), and
  // in all at most climb_share of the time limit.
  struct TimeCaps {
    double plateau_seconds = 5;
    double climb_share = 1.0 / 3;
  };
  void set_time_caps(TimeCaps caps) { caps_ = caps; }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  // A new phase from state `root` of `from` (whose space it replaces).
  void start_phase(StateSpace& from, std::uint32_t root);
  // The phases of a step: the first phase from the start; whether the climb
  // has spent its budget (a wide plateau turns best-first first); the state
  // to expand; its operators (the helpful ones, or all on a retry); one
  // successor, which ends the step when it is better than the phase's root.
  std::optional<SearchStatus> start_climb();
  bool out_of_budget();
  std::uint32_t next_state();
  std::vector<std::uint32_t> phase_operators(std::uint32_t id);
  std::optional<SearchStatus> try_successor(std::uint32_t id, std::uint32_t o);
  // Hands the search to the complete fallback.
  SearchStatus fall_back();
  // Whether phase state `id` is at the current goal: the agenda's prefix
  // (its entry's landmarks all reached), or the task's goal.
  bool at_current_goal(std::uint32_t id);
  // The facts of the states on a path just added to the plan (and of `bits`).
  void note_reached(std::uint32_t sid);
  // Whether `bits` reaches a landmark of the entry not reached yet.
  bool reaches_pending(const std::uint64_t* bits) const;
  // The heuristic's goal: the entries' goals and the landmarks still pending.
  void aim();
  // Moves on through the agenda while phase state `id` is at its current
  // goal; true when it is at the task's goal.
  bool advance_agenda(std::uint32_t id);

  std::unique_ptr<StateSpace> start_;                // the start alone
  std::unique_ptr<Heuristic> h_;
  std::unique_ptr<StateSpace> phase_;                // this phase's states, from its root
  std::vector<std::vector<std::uint32_t>> helpful_;  // per phase state
  std::vector<int> phase_h_;                         // per phase state: its h
  // A plateau wider than the budget: the phase goes on best-first (lowest h,
  // then first reached) until a better state turns up, for at most two
  // thirds of the time limit and the caps' plateau_seconds (or
  // kPlateauBudget expansions), before the fallback: a longer limit must not
  // keep the search longer on a plateau the fallback would leave sooner.
  std::priority_queue<std::pair<int, std::uint32_t>, std::vector<std::pair<int, std::uint32_t>>, std::greater<>>
      plateau_;
  bool on_plateau_ = false;
  std::size_t plateau_expanded_ = 0;
  double plateau_started_ = 0;  // seconds
  std::size_t next_ = 0;
  int best_h_ = 0;
  bool all_operators_ = false;  // the retry of a phase that ran dry
  bool started_ = false;
  std::vector<std::uint32_t> applicable_;
  std::unique_ptr<SearchAlgorithm> fallback_;
  bool falling_back_ = false;
  SearchStatistics before_fallback_;
  std::vector<std::vector<std::uint32_t>> agenda_, agenda_landmarks_;
  std::size_t entry_ = 0;              // the agenda's current entry
  std::vector<std::uint32_t> subgoal_;  // the goals of entries 0..entry_
  std::vector<std::uint32_t> pending_;  // the entry's landmarks not reached yet
  std::vector<std::uint64_t> reached_;  // the facts true somewhere on the plan so far
  static constexpr std::size_t kPhaseBudget = 2000;     // expansions, breadth-first
  static constexpr std::size_t kPlateauBudget = 1000000;  // then best-first
  TimeCaps caps_;
};

struct SearchSpec;
struct SearchContext;
// The ehc entry's search (registry.h), also the first search of anytime's.
Result<std::unique_ptr<HillClimbing>> make_climbing(const SearchSpec& spec, const SearchContext& c);

}  // namespace atomplan::planner
