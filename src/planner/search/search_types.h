// The searches' status and limits (their statistics are atomplan/planner.h's
// SearchStatistics), without the search algorithms themselves.
#pragma once

#include <cstddef>
#include <string>

#include "atomplan/planner.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

enum class SearchStatus { kInProgress, kSolved, kUnsolvable, kTimeLimit, kMemoryLimit, kExpansionLimit, kInterrupted };
std::string to_string(SearchStatus s);

struct SearchLimits {
  double seconds = 60;
  // What the search holds: its own structures and the atoms it adds to the
  // task's table (not the process's resident set: other threads' memory is
  // not the search's).
  std::size_t memory_bytes = std::size_t{4} << 30;
  long long max_expansions = -1;  // negative: none
  // Polled every step and inside long steps: a time limit over every phase
  // (its deadline), a signal, or the caller ends the search (see atomplan/stop.h).
  const StopFlag* stop = nullptr;
};

}  // namespace atomplan::planner
