// SearchAlgorithm: the base of every search. It owns the limits (time, memory,
// expansions, the stop flag) and the statistics once for all; an algorithm
// implements step(), one expansion, returning a status.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "planner/search/search_types.h"
#include "planner/task/task.h"

namespace atomplan::planner {

class SearchAlgorithm {
 public:
  SearchAlgorithm(const Task& task, SearchLimits limits) : task_(task), limits_(limits) {}
  virtual ~SearchAlgorithm() = default;

  SearchStatus run();
  // One step without the limits (for searches made of other searches); the
  // statistics' seconds still count from the first advance (read every 16
  // steps), for the parts that budget their own time (hill-climbing's caps).
  SearchStatus advance() {
    if ((advances_++ & 15) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (advances_ == 1) first_advance_ = now;
      stats_.seconds = std::chrono::duration<double>(now - first_advance_).count();
    }
    return step();
  }
  std::size_t memory() const { return memory_bytes(); }
  const std::vector<Transition>& plan() const { return plan_; }
  const SearchStatistics& statistics() const { return stats_; }
  // Called about once a second during run().
  void set_progress(std::function<void(const SearchStatistics&)> f) { progress_ = std::move(f); }
  // Called with each better plan as an anytime search finds it (the others
  // find one plan, returned by plan(), and never call it).
  virtual void set_on_plan(std::function<void(const std::vector<Transition>&, const SearchStatistics&)>) {}
  // Whether run() ended at a limit or a stop (an anytime search then reports
  // its best plan as solved).
  bool ended_at_limit() const { return ended_at_limit_; }

 protected:
  virtual SearchStatus step() = 0;
  virtual std::size_t memory_bytes() const = 0;
  // What a limit ends with: by default, no plan; an anytime search keeps
  // the best it has.
  virtual SearchStatus at_limit(SearchStatus limit) { return limit; }
  // For searches made of others: these statistics are `done` plus `sub`'s.
  void combine_statistics(const SearchStatistics& done, const SearchStatistics& sub) {
    stats_.expanded = done.expanded + sub.expanded;
    stats_.generated = done.generated + sub.generated;
    stats_.states = done.states + sub.states;
    stats_.evaluated = done.evaluated + sub.evaluated;
    stats_.best_h = sub.best_h;
  }

  const Task& task_;
  SearchLimits limits_;
  SearchStatistics stats_;
  std::vector<Transition> plan_;

 private:
  std::function<void(const SearchStatistics&)> progress_;
  bool ended_at_limit_ = false;
  std::uint64_t advances_ = 0;
  std::chrono::steady_clock::time_point first_advance_;
};

}  // namespace atomplan::planner
