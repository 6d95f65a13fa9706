// The planner's entry point (atomplan/planner.h): requests, typed reasons,
// limits in every phase, cancellation from another thread, the registry's
// checks, and calls on different tasks at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "pddl/pddl.h"
#include "atomplan/planner.h"
#include "planner/task/validate.h"

namespace atomplan::planner {
namespace {

std::string src(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/" + p; }

std::shared_ptr<Task> load(const std::vector<std::string>& files) {
  auto t = load_task(files);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().to_string());
  return t.ok() ? t.value() : nullptr;
}
std::shared_ptr<Task> paper() { return load({src("domains/manipulation.scm"), src("examples/paper-assembly/problem.scm")}); }

// A blocks task (carried in tests/data: free IPC benchmark data) far too big
// for breadth-first search within the tests' time.
std::shared_ptr<Task> big_blocks() {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, src("tests/data/benchmarks/ipc2000-blocks/domain.pddl"),
                            src("tests/data/benchmarks/ipc2000-blocks/track1/probBLOCKS-14-0.pddl"));
  EXPECT_TRUE(top.ok()) << (top.ok() ? "" : top.error().to_string());
  if (!top) return nullptr;
  auto t = make_task(std::move(kb), top.value());
  EXPECT_TRUE(t.ok());
  return t.ok() ? t.value() : nullptr;
}

bool has_kind(const PlanResult& r, Reason::Kind k) {
  return std::any_of(r.reasons.begin(), r.reasons.end(), [&](const Reason& x) { return x.kind == k; });
}

TEST(StopFlag, FollowsAnotherFlagForItsReason) {
  StopFlag caller, call;
  call.follow(&caller);
  EXPECT_FALSE(call.requested());
  EXPECT_FALSE(call.flagged());
  caller.request(StopReason::kSignal);
  EXPECT_TRUE(call.flagged());
  EXPECT_EQ(call.reason(), StopReason::kSignal);
  // Its own reason, once set, is kept.
  StopFlag own;
  own.follow(&caller);
  own.request(StopReason::kMemory);
  EXPECT_TRUE(own.requested());
  EXPECT_EQ(own.reason(), StopReason::kMemory);
  // A passed deadline stops it too, whatever the other flag says.
  StopFlag quiet, timed;
  timed.follow(&quiet);
  timed.set_deadline(-1);  // already passed
  EXPECT_TRUE(timed.requested());
  EXPECT_EQ(timed.reason(), StopReason::kTime);
}

TEST(PlanCall, SolvesThePaperTaskWithEverySearchAndEngine) {
  auto task = paper();
  ASSERT_TRUE(task);
  struct Case {
    std::string search, alias;
    Engine engine;
    std::size_t length;  // 0: any (a satisficing search)
  };
  for (const Case& c : {Case{"bfs", "", Engine::kAuto, 10}, Case{"bfs", "", Engine::kLifted, 10},
                        Case{"bfs", "", Engine::kGrounded, 10}, Case{"", "optimal", Engine::kAuto, 10},
                        Case{"", "fast", Engine::kAuto, 0}, Case{"gbfs(hff(), lmcount())", "", Engine::kAuto, 0}}) {
    PlanRequest request;
    request.search = c.search.empty() ? request.search : c.search;
    request.alias = c.alias;
    request.engine = c.engine;
    PlanResult r = plan(*task, request);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << c.search << c.alias;
    EXPECT_TRUE(validate_transitions(*task, r.plan).valid);
    if (c.length != 0) {
      EXPECT_EQ(r.plan.size(), c.length) << c.search << c.alias;
    }
    EXPECT_EQ(r.engine, c.engine == Engine::kLifted ? Engine::kLifted : Engine::kGrounded);
    EXPECT_FALSE(r.search.empty());
  }
}

TEST(PlanCall, RefusesBadRequestsWithTheirReason) {
  auto task = paper();
  ASSERT_TRUE(task);
  for (const char* search : {"astar(hff())", "astar(hadd())", "ehc(lmcount())", "astar(nosuch())", "dfs"}) {
    PlanRequest request;
    request.search = search;
    PlanResult r = plan(*task, request);
    EXPECT_EQ(r.status, PlanStatus::kBadRequest) << search;
    EXPECT_TRUE(has_kind(r, Reason::Kind::kBadRequest)) << search;
    EXPECT_TRUE(r.plan.empty());
  }
  PlanRequest alias;
  alias.alias = "slow";
  EXPECT_EQ(plan(*task, alias).status, PlanStatus::kBadRequest);
  // A time limit is a number of seconds, at least 0; infinity and limits
  // longer than the clock counts are none, never "at once".
  for (double bad : {std::nan(""), -1.0, -std::numeric_limits<double>::infinity()}) {
    PlanRequest r;
    r.seconds = bad;
    EXPECT_EQ(plan(*task, r).status, PlanStatus::kBadRequest) << bad;
  }
  for (double long_limit : {std::numeric_limits<double>::infinity(), 1e300, 1e10}) {
    PlanRequest r;
    r.seconds = long_limit;
    EXPECT_TRUE(plan(*task, r).solved()) << long_limit;
  }
}

TEST(PlanCall, TypedReasonsGiveTheStatus) {
  auto contradictory = load({src("domains/manipulation.scm"), src("tests/data/contradictions.scm")});
  ASSERT_TRUE(contradictory);
  PlanResult bad = plan(*contradictory, {});
  EXPECT_EQ(bad.status, PlanStatus::kBadInput);
  EXPECT_TRUE(has_kind(bad, Reason::Kind::kContradictoryFacts));

  auto unknown = load({src("domains/manipulation.scm"), src("tests/data/unknown-goal.scm")});
  ASSERT_TRUE(unknown);
  PlanResult u = plan(*unknown, {});
  EXPECT_EQ(u.status, PlanStatus::kUnsolvable);
  EXPECT_TRUE(has_kind(u, Reason::Kind::kUnknownObject));

  auto cycle = load({src("domains/manipulation.scm"), src("tests/data/impossible-cycle.scm")});
  ASSERT_TRUE(cycle);
  PlanResult c = plan(*cycle, {});
  EXPECT_EQ(c.status, PlanStatus::kUnsolvable);
  EXPECT_TRUE(has_kind(c, Reason::Kind::kSearchExhausted) || has_kind(c, Reason::Kind::kGoalUnreachable));
}

TEST(PlanCall, AnUnreachableGoalFactIsNamed) {
  std::ifstream in(src("domains/manipulation.scm"));
  std::stringstream domain;
  domain << in.rdbuf();
  const std::string problem = R"((Inheritance (Concept "robot") (Concept "robot"))
(Evaluation (Predicate "hand-free") (Concept "robot"))
(Inheritance (Concept "A") (Concept "object"))
(Inheritance (Concept "table") (Concept "fixed-object"))
(Evaluation (Predicate "on") (List (Concept "A") (Concept "table")))
(Evaluation (Predicate "clear") (Concept "A"))
(DefineLink (DefinedPredicate "goal") (And (Evaluation (Predicate "on") (List (Concept "table") (Concept "A")))))
)";
  auto task = parse_task(domain.str(), problem, Syntax::kAtomese);
  ASSERT_TRUE(task) << task.error().message;
  PlanRequest grounded;
  grounded.engine = Engine::kGrounded;
  PlanResult r = plan(*task.value(), grounded);
  EXPECT_EQ(r.status, PlanStatus::kUnsolvable);
  ASSERT_TRUE(has_kind(r, Reason::Kind::kGoalUnreachable));
  bool named = false;
  for (const Reason& why : r.reasons) {
    named = named || why.message.find(R"((ConceptNode "table") (ConceptNode "A"))") != std::string::npos;
  }
  EXPECT_TRUE(named) << r.reasons.front().message;
}

TEST(PlanCall, LimitsBelongToTheCall) {
  auto task = big_blocks();
  ASSERT_TRUE(task);
  PlanRequest expansions;
  expansions.max_expansions = 50;
  PlanResult e = plan(*task, expansions);
  EXPECT_EQ(e.status, PlanStatus::kExpansionLimit);
  EXPECT_TRUE(has_kind(e, Reason::Kind::kLimit));
  // What the search holds, not the process: a few megabytes are soon used up.
  PlanRequest memory;
  memory.memory_bytes = std::size_t{4} << 20;
  PlanResult m = plan(*task, memory);
  EXPECT_EQ(m.status, PlanStatus::kMemoryLimit);
  EXPECT_GT(m.statistics.peak_bytes, 0u);
  // A time limit too short for the grounding ends the call there.
  PlanRequest time;
  time.seconds = 1e-6;
  PlanResult t = plan(*task, time);
  EXPECT_EQ(t.status, PlanStatus::kTimeLimit);
  EXPECT_TRUE(t.plan.empty());
}

TEST(PlanCall, CancelledFromAnotherThread) {
  auto task = big_blocks();
  ASSERT_TRUE(task);
  StopFlag cancel;
  PlanRequest request;
  request.cancel = &cancel;
  request.seconds = 600;  // the cancel flag, not the limit, must end it
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cancel.request(StopReason::kCaller);
  });
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r = plan(*task, request);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  canceller.join();
  EXPECT_EQ(r.status, PlanStatus::kInterrupted);
  EXPECT_TRUE(has_kind(r, Reason::Kind::kLimit));
  EXPECT_LT(took, 60.0);  // not the search's end: it would take far longer
}

TEST(PlanCall, AnAnytimeSearchCancelledKeepsItsBestPlan) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, src("tests/data/benchmarks/ipc2000-blocks/domain.pddl"),
                            src("tests/data/benchmarks/ipc2000-blocks/track1/probBLOCKS-14-0.pddl"));
  ASSERT_TRUE(top.ok());
  auto task = make_task(std::move(kb), top.value());
  ASSERT_TRUE(task.ok());
  StopFlag cancel;
  PlanRequest request;
  request.alias = "anytime";
  request.cancel = &cancel;
  int plans = 0;
  request.on_plan = [&](const std::vector<Transition>&, const SearchStatistics&) {
    ++plans;
    cancel.request(StopReason::kCaller);  // stop at the first plan
  };
  PlanResult r = plan(*task.value(), request);
  EXPECT_EQ(plans, 1);
  EXPECT_EQ(r.status, PlanStatus::kInterrupted);
  EXPECT_TRUE(r.best_so_far);
  ASSERT_FALSE(r.plan.empty());
  EXPECT_TRUE(validate_transitions(*task.value(), r.plan).valid);
}

TEST(PlanCall, CallsOnDifferentTasksRunAtOnce) {
  std::vector<std::shared_ptr<Task>> tasks;
  for (int i = 0; i < 4; ++i) tasks.push_back(paper());
  std::vector<PlanResult> results(tasks.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    threads.emplace_back([&, i] {
      PlanRequest request;
      request.engine = i % 2 == 0 ? Engine::kGrounded : Engine::kLifted;
      results[i] = plan(*tasks[i], request);
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    ASSERT_EQ(results[i].status, PlanStatus::kSolved) << i;
    EXPECT_EQ(results[i].plan.size(), 10u) << i;
    EXPECT_TRUE(validate_transitions(*tasks[i], results[i].plan).valid) << i;
  }
}

TEST(PlanCall, OneTaskSharedByThreadsServesEachCall) {
  // Four threads, five calls each, on one task: the lifted engine and the
  // replays intern atoms into its knowledge base, so the calls take turns
  // (planner.h); each gets its whole, valid plan.
  auto task = paper();
  ASSERT_TRUE(task);
  std::vector<std::vector<PlanResult>> results(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < results.size(); ++i) {
    threads.emplace_back([&, i] {
      for (int k = 0; k < 5; ++k) {
        PlanRequest request;
        request.engine = (i + static_cast<std::size_t>(k)) % 2 == 0 ? Engine::kGrounded : Engine::kLifted;
        request.search = k % 3 == 2 ? "gbfs(hff())" : "bfs";
        results[i].push_back(plan(*task, request));
        const ValidationReport replay = validate_transitions(*task, results[i].back().plan);
        EXPECT_TRUE(replay.valid) << replay.message;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (const auto& per_thread : results) {
    for (const PlanResult& r : per_thread) {
      ASSERT_EQ(r.status, PlanStatus::kSolved);
      EXPECT_GE(r.plan.size(), 10u);
    }
  }
}

TEST(PlanCall, ACallWaitingForItsTurnEndsAtItsLimit) {
  auto task = big_blocks();
  ASSERT_TRUE(task);
  PlanRequest slow;  // bfs on 14 blocks: runs until cancelled
  StopFlag cancel;
  slow.cancel = &cancel;
  slow.seconds = 30;
  std::thread first([&] { plan(*task, slow); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  PlanRequest waiting;
  waiting.seconds = 0.2;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = plan(*task, waiting);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cancel.request(StopReason::kCaller);
  first.join();
  EXPECT_EQ(r.status, PlanStatus::kTimeLimit);
  ASSERT_FALSE(r.reasons.empty());
  EXPECT_NE(r.reasons[0].message.find("another call"), std::string::npos) << r.reasons[0].message;
  EXPECT_LT(waited, 5.0);  // its own limit, not the first call's 30 s
}

}  // namespace
}  // namespace atomplan::planner
