// The planner's one entry point: a task and a request in, a result out.
//
//   planner::PlanRequest request;
//   request.alias = "fast";               // or request.search = "astar(lmcut())"
//   request.seconds = 5;                  // every phase: grounding, search, polishing
//   planner::PlanResult r = planner::plan(*task, request);
//   if (r.solved()) for (const Transition& t : r.plan) ...
//
// plan() does what `atomplan plan` does: it refuses what it can tell without
// searching (typed reasons), picks the engine (grounded where the domain
// allows it, else lifted, or as asked), finds the interchangeable objects,
// builds the search from the registry (search_factory.h), runs it within the
// limits, shortens and polishes a satisficing search's plan in the time left,
// and replays the plan through the matcher on the task as read: a plan in a
// result always reaches the goal (a failed replay is kInternalError, with no
// plan).
//
// Cancellation: set PlanRequest::cancel to a StopFlag the caller owns;
// flag->request(StopReason::kCaller) from any thread (or a signal handler)
// ends the call within milliseconds, whatever phase it is in, with the best
// plan found so far (if any; best_so_far is then set).
//
// Threads: plan() keeps no state between calls and touches no global
// mutable state. Calls on Tasks of different knowledge bases run at once in
// different threads. A Task (or Tasks of one knowledge base) may be shared
// between threads too: its calls take turns, since each interns atoms into
// the knowledge base's table (the lifted engine's states, the grounding's
// facts, the replay); a call waiting for its turn still ends at its limits
// and its cancel flag. While a call runs, other threads may read that
// table's atoms but not add to it (atomspace/atom_table.h). Below this
// call, an ObjectSymmetries and a GroundedTask's const methods may be shared
// between threads; GroundedTask::is_goal (a goal with variables runs the
// matcher) and the searches may not. Results own everything they hold but
// the Transitions' handles, which name atoms of the Task's knowledge base.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "planner/reason.h"
#include "planner/search_types.h"
#include "planner/task.h"
#include "util/stop.h"

namespace atomplan::planner {

enum class Engine { kAuto, kLifted, kGrounded };
std::string to_string(Engine e);

struct PlanRequest {
  // The search, in the registry's syntax ("bfs", "astar(lmcut())", ...), or
  // an alias ("fast", "optimal", "anytime"), which overrides it.
  std::string search = "bfs";
  std::string alias;
  Engine engine = Engine::kAuto;
  bool symmetry = true;  // grounded engine: merge states that differ by interchangeable objects
  int perimeter = kAutoPerimeter;  // grounded bfs: the goal perimeter's depth (0: none; search.h)
  bool improve = true;   // shorten and polish a satisficing search's plan, in the time left

  // Limits of this call. `seconds` counts every phase; `memory_bytes` what the
  // grounding and the search hold (their own structures and the atoms they
  // add), not the process's resident set.
  double seconds = 60;
  std::size_t memory_bytes = std::size_t{4} << 30;
  long long max_expansions = -1;  // negative: none
  const StopFlag* cancel = nullptr;

  // Called on the planning thread: progress about once a second, each
  // improvement of an anytime search, and notes a person may want to read
  // ("using the lifted engine: ...", "plan shortened from 12 to 10 steps").
  std::function<void(const SearchStatistics&)> on_progress;
  std::function<void(const std::vector<Transition>&, const SearchStatistics&)> on_plan;
  std::function<void(const std::string&)> on_note;
};

enum class PlanStatus {
  kSolved,          // a plan (replayed: it reaches the goal)
  kUnsolvable,      // proven: no plan exists
  kBadInput,        // the task contradicts itself (e.g. contradictory facts)
  kBadRequest,      // the request cannot run: unknown search, engine that cannot read the domain
  kTimeLimit,
  kMemoryLimit,
  kExpansionLimit,
  kInterrupted,     // the caller's cancel flag (or a signal through it)
  kInternalError,   // a plan was found that does not replay: a bug, never a plan
};
std::string to_string(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::kInternalError;
  std::vector<Transition> plan;  // with kSolved, and with a limit when best_so_far
  bool best_so_far = false;      // a limit or the cancel flag ended the search; `plan` is its best
  std::vector<Reason> reasons;   // why there is no plan
  std::string search;            // the search that ran (an alias expanded)
  Engine engine = Engine::kLifted;  // the engine used
  SearchStatistics statistics;
  double grounding_seconds = 0;  // grounding and symmetry detection
  std::size_t operators = 0, facts = 0;        // grounded engine: the grounded task's size
  // Grounded engine: operators the grounding dropped as never applicable, and
  // as leading only to dead ends (GroundedTask::pruned_operators, dead_end_operators).
  std::size_t inapplicable_operators = 0, dead_end_operators = 0;
  std::vector<std::size_t> interchangeable;    // sizes of the classes of interchangeable objects
  std::size_t found_length = 0;  // the search's plan, before shortening and polishing

  bool solved() const { return status == PlanStatus::kSolved; }
};

PlanResult plan(const Task& task, const PlanRequest& request);

}  // namespace atomplan::planner
