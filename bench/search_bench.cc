// In-process planner benchmark (Google Benchmark): loading, grounding,
// breadth-first search and the whole planning call (planner::plan) on the
// paper task and IPC-2000 blocks instances, so
// that their costs can be seen apart from process start-up. Asserts nothing
// about time; it checks only that each search solves its task.
//
//   search_bench [--benchmark_filter=...]   (run from the project root, beside ../shared)
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "pddl/pddl.h"
#include "planner/grounding/grounded_task.h"
#include "atomplan/planner.h"
#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/breadth_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/packed_states.h"
#include "planner/search/paper.h"
#include "planner/search/portfolio.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_registry.h"
#include "planner/search/state_space.h"
#include "planner/analysis/symmetry.h"
#include "planner/task/task.h"

using namespace atomplan;

namespace {

std::shared_ptr<planner::Task> load(const std::string& domain, const std::string& problem) {
  if (!pddl::is_pddl_file(domain)) {
    auto t = planner::load_task({domain, problem});
    return t ? t.value() : nullptr;
  }
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, domain, problem);
  if (!top) return nullptr;
  auto t = planner::make_task(std::move(kb), top.value());
  return t ? t.value() : nullptr;
}

const std::string kPaperDomain = "domains/manipulation.scm";
const std::string kPaperProblem = "examples/paper-assembly/problem.scm";
const std::string kBlocks = "../shared/benchmarks/ipc2000-blocks/";

void BM_LoadPaperTask(benchmark::State& state) {
  for (auto _ : state) {
    auto t = load(kPaperDomain, kPaperProblem);
    if (!t) state.SkipWithError("cannot load the paper task");
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_LoadPaperTask)->Unit(benchmark::kMillisecond);

void BM_GroundPaperTask(benchmark::State& state) {
  auto t = load(kPaperDomain, kPaperProblem);
  if (!t) return state.SkipWithError("cannot load the paper task");
  for (auto _ : state) {
    auto g = planner::GroundedTask::ground(*t);
    auto sym = planner::ObjectSymmetries::find(*t, *g.value());
    benchmark::DoNotOptimize(sym);
  }
}
BENCHMARK(BM_GroundPaperTask)->Unit(benchmark::kMillisecond);

void bfs(benchmark::State& state, const std::string& domain, const std::string& problem, bool symmetry) {
  auto t = load(domain, problem);
  if (!t) return state.SkipWithError("cannot load the task");
  auto g = planner::GroundedTask::ground(*t);
  if (!g) return state.SkipWithError("cannot ground the task");
  planner::ObjectSymmetries sym;
  if (symmetry) sym = planner::ObjectSymmetries::find(*t, *g.value());
  long long expanded = 0;
  for (auto _ : state) {
    planner::GroundedBreadthFirstSearch search(*t, *g.value(), {}, &sym, static_cast<int>(state.range(0)));
    if (search.run() != planner::SearchStatus::kSolved) return state.SkipWithError("not solved");
    expanded = search.statistics().expanded;
  }
  state.counters["expanded"] = static_cast<double>(expanded);
}

void BM_BfsPaperTask(benchmark::State& state) { bfs(state, kPaperDomain, kPaperProblem, true); }
// The argument: the goal perimeter's depth (0: plain breadth-first search; -1:
// grown as needed, the planner's default).
BENCHMARK(BM_BfsPaperTask)->Arg(0)->Arg(-1)->Unit(benchmark::kMillisecond);

void BM_BfsPaperTaskNoSymmetry(benchmark::State& state) { bfs(state, kPaperDomain, kPaperProblem, false); }
BENCHMARK(BM_BfsPaperTaskNoSymmetry)->Arg(0)->Arg(-1)->Unit(benchmark::kMillisecond);

// The whole planning call a robot makes (planner::plan: checks, grounding,
// symmetries, search, replay), repeated in one process on one loaded task.
// Aim: at most 0.3 ms a call on the paper's task.
void plan_call(benchmark::State& state, const std::string& domain, const std::string& problem,
               const std::string& alias) {
  auto t = load(domain, problem);
  if (!t) return state.SkipWithError("cannot load the task");
  planner::PlanRequest request;
  request.alias = alias;
  std::size_t length = 0;
  for (auto _ : state) {
    planner::PlanResult r = planner::plan(*t, request);
    if (!r.solved()) return state.SkipWithError("not solved");
    length = r.plan.size();
  }
  state.counters["length"] = static_cast<double>(length);
}
void BM_PlanCallPaperTask(benchmark::State& state) { plan_call(state, kPaperDomain, kPaperProblem, ""); }
BENCHMARK(BM_PlanCallPaperTask)->Unit(benchmark::kMicrosecond);
void BM_PlanCallPaperTaskFast(benchmark::State& state) { plan_call(state, kPaperDomain, kPaperProblem, "fast"); }
BENCHMARK(BM_PlanCallPaperTaskFast)->Unit(benchmark::kMicrosecond);

void BM_BfsBlocks8_0(benchmark::State& state) {
  bfs(state, kBlocks + "domain.pddl", kBlocks + "track1/probBLOCKS-8-0.pddl", true);
}
BENCHMARK(BM_BfsBlocks8_0)->Arg(0)->Arg(-1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
