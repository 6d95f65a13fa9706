// Lessons learnt: the plans that solved tasks and the outcomes of executed
// steps, in a store that several robots may share (the paper's "sharing of
// lessons learnt": an agent need not solve again what another solved).
//
// A plan is keyed by its task's canonical form: the domain's actions, the
// facts and the goal, with the objects renamed by their roles (colour
// refinement over the facts: an object is named by what it is on, what is on
// it, what the goal says of it, ..., ties broken by name), so that a task
// met again under other object names is recognised when the roles tell the
// objects apart. A remembered plan is never used unchecked: it is mapped to
// the task's objects and replayed through the matcher on the task as it is
// now; a plan that does not replay is reported as stale and not used.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atomplan/planner.h"
#include "persist/store.h"

namespace atomplan::persist {

// The canonical form of a task.
struct TaskForm {
  std::string key;                   // 32 hex digits: a hash of the canonical text
  std::string domain;                // 16 hex digits: a hash of the actions alone
  std::vector<std::string> objects;  // the task's objects in canonical order
  std::string summary;               // the goal, in the task's own names
};
TaskForm canonical_form(const planner::Task& task);

// What an executed step ended as.
enum class Outcome { kDone, kGraspFailed, kDropped, kFailed };
const char* to_string(Outcome o);

// What the search that found a plan promised of it: nothing, the fewest
// steps (bfs, astar with cost=one) or the least cost (astar with an
// admissible heuristic). A remembered plan answers a request only when it
// keeps the request's promise.
enum class Promise { kNone, kShortest, kCheapest };
const char* to_string(Promise p);   // "none", "shortest", "cheapest"
const char* describe(Promise p);    // "no bound", "the fewest steps", "the least cost"
// What a search (or, with `is_alias`, an alias) promises.
Promise promise_of(const std::string& search, bool is_alias);
// Whether a plan found with promise `remembered` answers a request that asks
// `asked` (without action costs, the fewest steps are the least cost).
bool keeps(Promise remembered, Promise asked, bool has_costs);

struct PlanLesson {
  std::string task_key, domain, summary;
  std::string promise;  // to_string(Promise) of the search that found it
  std::vector<std::string> steps;  // in the names of the task it was learnt on
  double learnt_at = 0;            // seconds since the epoch
  std::string learnt_by;
  long long uses = 0;
};

// Per action and object: how often each outcome happened.
struct OutcomeCount {
  std::string action, object;
  long long done = 0, grasp_failed = 0, dropped = 0, failed = 0;
  long long total() const { return done + grasp_failed + dropped + failed; }
};

// The name lessons are recorded under: `given`, or the host's name.
std::string agent_name(const std::string& given);

class Lessons {
 public:
  // `agent` names this robot or process in what it records.
  Lessons(Store& store, std::string agent);
  ~Lessons();

  struct Recalled {
    std::vector<planner::Transition> plan;
    double age_seconds = 0;
    std::string learnt_by;
    long long uses = 0;  // before this one
    Promise promise = Promise::kNone;
  };
  // The remembered plan of `task`, replayed on it; nullopt when none is
  // remembered, or (with `stale` set to why) when it no longer replays.
  Result<std::optional<Recalled>> recall(const planner::Task& task, std::string* stale = nullptr);
  // Remembers a plan that solves `task` (replacing an older one).
  Status remember(const planner::Task& task, const std::vector<planner::Transition>& plan,
                  Promise promise = Promise::kNone);
  // One executed step: its action, its objects (the first is the one moved)
  // and how it ended.
  Status record(const std::string& action, const std::vector<std::string>& args, Outcome outcome,
                const std::string& message);

  Result<std::vector<PlanLesson>> plans();
  Result<std::vector<OutcomeCount>> outcomes();
  // The objects whose grasps failed or that dropped at least `min_faults`
  // times and in at least `rate` of their steps, with a sentence each.
  Result<std::vector<std::string>> troublesome(long long min_faults = 2, double rate = 0.3);

  Store& store() { return store_; }
  const std::string& agent() const { return agent_; }

 private:
  // Prepared once each (a PostgreSQL connection keeps what it prepared).
  Result<Statement*> statement(const char* sql);

  Store& store_;
  std::string agent_;
  std::map<std::string, std::unique_ptr<Statement>, std::less<>> statements_;
};

// Plans through memory: a remembered plan that replays and keeps the
// request's promise is the answer (`recalled` says how old and whose);
// otherwise the planner's, which is then remembered with its promise. `note` receives what the memory did (stale, remembered).
planner::PlanResult plan_with_lessons(Lessons& lessons, const planner::Task& task,
                                      const planner::PlanRequest& request,
                                      std::optional<Lessons::Recalled>* recalled = nullptr);

}  // namespace atomplan::persist
