// Helpers of the search tests (heuristics_test.cc, landmarks_test.cc): the
// benchmark tasks of tests/data/benchmarks, searches run on them, and plans
// checked by the validator.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "atomplan/planner.h"
#include "pddl/pddl.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/registry.h"
#include "planner/landmarks/goal_agenda.h"
#include "planner/search/best_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/registry.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"

namespace atomplan::planner::testing {

inline std::string bench(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/benchmarks/" + p; }

struct SearchRun {
  SearchStatus status;
  std::vector<Transition> plan;
  SearchStatistics stats;
};

inline SearchRun best_first(const Task& task, BestFirstSearch::Kind kind, const std::string& h) {
  auto g = GroundedTask::ground(task);
  EXPECT_TRUE(g.ok());
  auto heur = make_heuristic(h, *g.value());
  EXPECT_TRUE(heur.ok()) << (heur.ok() ? "" : heur.error().message);
  BestFirstSearch s(task, *g.value(), {}, kind, std::move(heur.value()));
  SearchStatus st = s.run();
  return {st, s.plan(), s.statistics()};
}

inline SearchRun bfs(const Task& task) {
  auto g = GroundedTask::ground(task);
  GroundedBreadthFirstSearch s(task, *g.value(), {});
  SearchStatus st = s.run();
  return {st, s.plan(), s.statistics()};
}

inline bool valid(const Task& task, const std::vector<Transition>& plan) {
  std::vector<PlanStep> steps;
  for (const Transition& t : plan) {
    const Action& a = task.actions[static_cast<std::size_t>(t.action)];
    steps.push_back(PlanStep{a.name, task.step_args(a, t.values), 0});
  }
  ValidationReport r = validate_plan(task, steps);
  EXPECT_TRUE(r.valid) << r.message;
  return r.valid;
}

// A benchmark task: domain and problem paths under tests/data/benchmarks.
inline std::shared_ptr<Task> benchmark_task(const std::string& domain, const std::string& problem) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, bench(domain), bench(problem));
  EXPECT_TRUE(top.ok()) << problem << ": " << (top.ok() ? "" : top.error().to_string());
  if (!top) return nullptr;
  auto task = make_task(std::move(kb), top.value());
  EXPECT_TRUE(task.ok()) << problem;
  return task.ok() ? task.value() : nullptr;
}

inline std::shared_ptr<Task> blocks(const std::string& problem) {
  return benchmark_task("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track1/" + problem);
}


inline SearchRun configured(const Task& task, const std::string& text, SearchLimits limits = {}) {
  auto g = GroundedTask::ground(task);
  EXPECT_TRUE(g.ok());
  auto spec = parse_search(text);
  EXPECT_TRUE(spec.ok()) << text;
  LiftedSuccessorGenerator lifted(task);
  auto search = make_search(spec.value(), {task, g.value().get(), &lifted, nullptr, limits});
  EXPECT_TRUE(search.ok()) << (search.ok() ? "" : search.error().message);
  SearchStatus st = search.value()->run();
  return {st, search.value()->plan(), search.value()->statistics()};
}



// FF's hill-climbing with h_FF over the goal agenda, greedy search with h_FF behind it.
inline std::unique_ptr<HillClimbing> hill_climbing(const Task& task, GroundedTask& g, SearchLimits limits) {
  auto ehc = std::make_unique<HillClimbing>(
      task, g, limits, std::move(make_heuristic("hff", g).value()),
      std::make_unique<BestFirstSearch>(task, g, limits, BestFirstSearch::Kind::kGreedy,
                                                std::move(make_heuristic("hff", g).value())));
  ehc->set_agenda(goal_agenda(g));
  return ehc;
}

// The same with the landmark agenda (landmarks found from the start state).
inline std::unique_ptr<HillClimbing> landmark_climbing(const Task& task, GroundedTask& g, SearchLimits limits) {
  auto ehc = std::make_unique<HillClimbing>(
      task, g, limits, std::move(make_heuristic("hff", g).value()),
      std::make_unique<BestFirstSearch>(task, g, limits, BestFirstSearch::Kind::kGreedy,
                                                std::move(make_heuristic("hff", g).value())));
  const std::vector<std::uint64_t> init = g.pack(task.initial);
  ehc->set_agenda(landmark_agenda(g, LandmarkGraph::find(g, init.data()), init.data()));
  return ehc;
}

// The climb that `make` builds solves the benchmark task without its
// fallback, and the plan replays.
inline void climb_solves_without_falling_back(
    const std::string& domain, const std::string& problem,
    std::unique_ptr<HillClimbing> (*make)(const Task&, GroundedTask&, SearchLimits)) {
  auto task = benchmark_task(domain, problem);
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  SearchLimits limits;
  limits.seconds = 120;  // a guard: it takes a fraction of a second (~15 s under AddressSanitizer)
  auto ehc = make(*task, *g.value(), limits);
  ASSERT_EQ(ehc->run(), SearchStatus::kSolved);
  EXPECT_FALSE(ehc->fell_back());
  EXPECT_TRUE(valid(*task, ehc->plan()));
}


}  // namespace atomplan::planner::testing
