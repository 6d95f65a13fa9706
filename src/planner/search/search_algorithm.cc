#include "planner/search/search_algorithm.h"

#include <algorithm>
#include <chrono>

namespace atomplan::planner {

using Clock = std::chrono::steady_clock;

std::string to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::kInProgress: return "in progress";
    case SearchStatus::kSolved: return "solved";
    case SearchStatus::kUnsolvable: return "unsolvable";
    case SearchStatus::kTimeLimit: return "time limit";
    case SearchStatus::kMemoryLimit: return "memory limit";
    case SearchStatus::kExpansionLimit: return "expansion limit";
    case SearchStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

SearchStatus SearchAlgorithm::run() {
  const auto start = Clock::now();
  auto last_progress = start;
  const std::size_t table_at_start = task_.kb->table().bytes_used();
  auto held = [&] {
    const std::size_t table = task_.kb->table().bytes_used();
    return memory_bytes() + (table > table_at_start ? table - table_at_start : 0);
  };
  SearchStatus status = SearchStatus::kInProgress;
  // The clock is read every `stride` steps, the stride adapted so that
  // checks come about every millisecond whatever a step costs (a blind
  // search's step takes a microsecond, an A* step with LM-cut on a large
  // task milliseconds): a limit is overshot by a few milliseconds at most.
  long long stride = 1, next_check = 0;
  auto last_check = start;
  auto limit = [&](SearchStatus why) {
    ended_at_limit_ = true;
    return at_limit(why);
  };
  for (long long n = 0; status == SearchStatus::kInProgress; ++n) {
    // Every step: the flag alone (a signal, the caller, the grounding's
    // memory); the deadline with the clock checks below.
    if (limits_.stop != nullptr && (limits_.stop->flagged() || (n == next_check && limits_.stop->requested()))) {
      const StopReason why = limits_.stop->reason();
      stats_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      status = limit(why == StopReason::kTime     ? SearchStatus::kTimeLimit
                     : why == StopReason::kMemory ? SearchStatus::kMemoryLimit
                                                  : SearchStatus::kInterrupted);
      break;
    }
    if (limits_.max_expansions >= 0 && stats_.expanded >= limits_.max_expansions) {
      status = limit(SearchStatus::kExpansionLimit);
      break;
    }
    if (n == next_check) {
      auto now = Clock::now();
      const double since = std::chrono::duration<double>(now - last_check).count();
      if (since < 0.0005 && stride < 4096) stride *= 2;
      if (since > 0.002 && stride > 1) stride /= 2;
      next_check = n + stride;
      last_check = now;
      stats_.seconds = std::chrono::duration<double>(now - start).count();
      if (stats_.seconds > limits_.seconds) {
        status = limit(SearchStatus::kTimeLimit);
        break;
      }
      const std::size_t used = held();
      stats_.peak_bytes = std::max(stats_.peak_bytes, used);
      if (used > limits_.memory_bytes) {
        status = limit(SearchStatus::kMemoryLimit);
        break;
      }
      if (progress_ && now - last_progress > std::chrono::seconds(1)) {
        progress_(stats_);
        last_progress = now;
      }
    }
    status = step();
    // A step that a stop cut short (a lifted expansion under the limits)
    // proves nothing: the limit ended the search.
    if (status == SearchStatus::kUnsolvable && limits_.stop != nullptr && limits_.stop->flagged()) {
      const StopReason why = limits_.stop->reason();
      status = limit(why == StopReason::kTime     ? SearchStatus::kTimeLimit
                     : why == StopReason::kMemory ? SearchStatus::kMemoryLimit
                                                  : SearchStatus::kInterrupted);
    }
  }
  stats_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  stats_.peak_bytes = std::max(stats_.peak_bytes, held());
  return status;
}

}  // namespace atomplan::planner
