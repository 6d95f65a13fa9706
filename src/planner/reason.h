// Why a task has no plan, by kind (planner.h, diagnose() in task.h).
#pragma once

#include <string>

namespace atomplan::planner {

struct Reason {
  enum class Kind {
    kContradictoryFacts,  // facts the domain declares exclusive contradict
    kStaticGoalFalse,     // a goal check no action can change is false, e.g. (Equal o1 o2)
    kUnknownObject,       // the goal names an object no fact or action mentions
    kGoalNeverAdded,      // no action adds a goal fact and the initial state lacks it
    kGoalUnreachable,     // a goal fact never holds, even with deletes ignored
    kSearchExhausted,     // every reachable state was searched
    kLimit,               // a limit or the cancel flag ended the call
    kBadRequest,          // the request: the message says what to change
    kReplayFailed,        // internal: the plan found does not replay
  };
  Kind kind;
  std::string message;
};

// Whether the reasons make the task bad input (contradictory facts) rather
// than unsolvable.
inline bool is_contradiction(const Reason& r) { return r.kind == Reason::Kind::kContradictoryFacts; }

}  // namespace atomplan::planner
