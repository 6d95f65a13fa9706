// The searches' status, limits and statistics: what a planning call's
// result (planner.h) reports, without the search algorithms themselves.
#pragma once

#include <cstddef>
#include <string>

#include "util/stop.h"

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
  // (its deadline), a signal, or the caller ends the search (see util/stop.h).
  const StopFlag* stop = nullptr;
};

struct SearchStatistics {
  int best_h = -1;  // heuristic searches: the best h seen so far
  long long expanded = 0;
  long long generated = 0;
  long long states = 0;  // distinct states stored (BFS) / nodes stored (paper)
  long long evaluated = 0;  // best-first searches: states whose h was computed
  double seconds = 0;
  std::size_t peak_bytes = 0;  // the search's own data structures
  int perimeter = 0;                 // grounded BFS: the goal perimeter's depth ...
  std::size_t perimeter_states = 0;  // ... and its partial states
};

// Grounded breadth-first search: a goal perimeter grown as needed (search.h).
inline constexpr int kAutoPerimeter = -1;

}  // namespace atomplan::planner
