// Action costs in the searches and heuristics: A* finds a cheapest plan (on
// both engines, with every admissible heuristic), checked against an
// exhaustive uniform-cost search on random tasks and against Fast
// Downward's optimal costs on IPC instances (REFERENCE.tsv, read from
// ../shared where present); the heuristics' values under each cost type;
// the cost types of LAMA (cost=one, plusone) in the search syntax; anytime
// search improving cost.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <queue>
#include <random>
#include <sstream>

#include <absl/container/flat_hash_map.h>

#include "pddl/pddl.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/registry.h"
#include "atomplan/planner.h"
#include "planner/search/registry.h"
#include "planner/task/successors.h"
#include "planner/task/diagnose.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"
#include "pddl_helpers.h"

namespace atomplan::planner {
namespace {

using test::load_pddl;
std::shared_ptr<Task> load(const std::string& d, const std::string& p) { return load_pddl(d, p); }
const char* const kRoads = test::kRoadsDomain;
const std::string kRoadsProblem = test::roads_problem(true);

// The searches' own plans, unpolished.
PlanResult plan_with(const Task& task, const std::string& search, Engine engine = Engine::kAuto) {
  return test::plan_with(task, search, engine, false);
}

// The cheapest plan's cost by uniform-cost search over the lifted engine's
// states (the matcher's successors), independent of the grounding, the
// heuristics and the searches; -1 when no goal is reachable.
long long cheapest_cost(const Task& task, std::size_t max_states = 200000) {
  LiftedSuccessorGenerator gen(task);
  std::map<State, long long> best;
  using Item = std::pair<long long, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  best[task.initial] = 0;
  open.push({0, task.initial});
  std::vector<Transition> ts;
  std::vector<State> next;
  while (!open.empty()) {
    auto [g, s] = open.top();
    open.pop();
    if (best[s] < g) continue;
    if (gen.is_goal(s)) return g;
    ts.clear();
    next.clear();
    gen.expand(s, ts, next);
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const long long c = g + task.search_cost(ts[i]);
      auto it = best.find(next[i]);
      if (it != best.end() && it->second <= c) continue;
      best[next[i]] = c;
      if (best.size() > max_states) return -2;
      open.push({c, next[i]});
    }
  }
  return -1;
}

TEST(Costs, AStarFindsTheCheapestPlanNotTheShortest) {
  auto task = load(kRoads, kRoadsProblem);
  ASSERT_TRUE(task);
  EXPECT_EQ(cheapest_cost(*task), 7);
  for (const char* search : {"astar(lmcut())", "astar(hmax())", "astar(blind())"}) {
    for (Engine e : {Engine::kGrounded, Engine::kLifted}) {
      PlanResult r = plan_with(*task, search, e);
      ASSERT_TRUE(r.solved()) << search;
      EXPECT_EQ(r.plan.size(), 2u) << search << " " << to_string(e);
      EXPECT_EQ(task->cost(r.plan), 7) << search << " " << to_string(e);
    }
  }
  // Counting steps instead (cost=one, and bfs): the one flight.
  for (const char* search : {"astar(lmcut(), cost=one)", "bfs"}) {
    PlanResult r = plan_with(*task, search);
    ASSERT_TRUE(r.solved()) << search;
    EXPECT_EQ(r.plan.size(), 1u) << search;
    EXPECT_EQ(task->cost(r.plan), 100) << search;
  }
  // The optimal alias minimises cost; the notes say when a search counts steps.
  PlanRequest optimal;
  optimal.alias = "optimal";
  std::vector<std::string> notes;
  optimal.on_note = [&](const std::string& n) { notes.push_back(n); };
  PlanResult r = plan(*task, optimal);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(task->cost(r.plan), 7);
  for (const std::string& n : notes) EXPECT_EQ(n.find("counts steps"), std::string::npos) << n;
  PlanRequest fast;
  fast.alias = "fast";
  notes.clear();
  fast.on_note = optimal.on_note;
  ASSERT_TRUE(plan(*task, fast).solved());
  bool said = false;
  for (const std::string& n : notes) said = said || n.find("counts steps, not costs") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(Costs, HeuristicsCountCostsUnderEachCostType) {
  auto task = load(kRoads, kRoadsProblem);
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  EXPECT_FALSE(g.value()->unit_costs());
  const std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  auto h = [&](const std::string& name, CostType type) {
    auto made = make_heuristic(name, *g.value(), type);
    EXPECT_TRUE(made.ok());
    return made.value()->compute(init.data());
  };
  // Normal costs: the road (3 + 4) beats the flight (100).
  for (const char* name : {"hmax", "hadd", "hff", "lmcut"}) EXPECT_EQ(h(name, CostType::kNormal), 7) << name;
  // Each step 1: the flight, one step.
  for (const char* name : {"hmax", "hadd", "hff", "lmcut"}) EXPECT_EQ(h(name, CostType::kOne), 1) << name;
  // Plus one: 4 + 5 by road.
  for (const char* name : {"hmax", "hadd", "hff", "lmcut"}) EXPECT_EQ(h(name, CostType::kPlusOne), 9) << name;
  // Blind: the least a step costs (3), 0 at the goal.
  EXPECT_EQ(h("blind", CostType::kNormal), 3);
  EXPECT_EQ(h("blind", CostType::kOne), 1);
  EXPECT_EQ(h("goalcount", CostType::kNormal), 1);
}

TEST(Costs, ZeroCostActionsAreFreeButPlusOneCountsThem) {
  // Two free moves reach the goal; one paid jump costs 1.
  const char* domain =
      "(define (domain z) (:requirements :strips :action-costs) (:predicates (s0) (s1) (s2))"
      " (:functions (total-cost) - number)"
      " (:action m1 :parameters () :precondition (s0) :effect (and (s1) (not (s0)) (increase (total-cost) 0)))"
      " (:action m2 :parameters () :precondition (s1) :effect (and (s2) (not (s1)) (increase (total-cost) 0)))"
      " (:action jump :parameters () :precondition (s0) :effect (and (s2) (not (s0)) (increase (total-cost) 1))))";
  const char* problem = "(define (problem z1) (:domain z) (:init (s0)) (:goal (s2)) (:metric minimize (total-cost)))";
  auto task = load(domain, problem);
  ASSERT_TRUE(task);
  PlanResult r = plan_with(*task, "astar(lmcut())");
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(task->cost(r.plan), 0);
  EXPECT_EQ(r.plan.size(), 2u);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  const std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  EXPECT_EQ(make_heuristic("hff", *g.value(), CostType::kNormal).value()->compute(init.data()), 0);
  EXPECT_EQ(make_heuristic("hff", *g.value(), CostType::kPlusOne).value()->compute(init.data()), 2);  // jump: 1 + 1
  EXPECT_EQ(make_heuristic("blind", *g.value(), CostType::kNormal).value()->compute(init.data()), 0);
}

TEST(Costs, AnytimeSearchImprovesCost) {
  auto task = load(kRoads, kRoadsProblem);
  ASSERT_TRUE(task);
  PlanRequest r;
  r.alias = "anytime";
  r.seconds = 5;
  std::vector<double> costs;
  r.on_plan = [&](const std::vector<Transition>& p, const SearchStatistics&) { costs.push_back(task->cost(p)); };
  PlanResult res = plan(*task, r);
  ASSERT_TRUE(res.solved());
  EXPECT_EQ(task->cost(res.plan), 7);
  ASSERT_FALSE(costs.empty());
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LT(costs[i], costs[i - 1]);
}

TEST(Costs, SearchSyntaxTakesACostType) {
  auto s = parse_search("gbfs(hff(), lmcount(), cost=plusone)");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->heuristics.size(), 2u);
  EXPECT_EQ(s->cost, CostType::kPlusOne);
  EXPECT_EQ(parse_search("astar(lmcut())")->cost, CostType::kNormal);
  EXPECT_EQ(parse_search("ehc(hff(),cost=one)")->cost, CostType::kOne);
  for (const char* bad : {"gbfs(cost=one)", "gbfs(hff(), cost=cheap)", "gbfs(hff(), cost=one, hadd())",
                          "gbfs(hff(), cost=)"}) {
    auto r = parse_search(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("cost="), std::string::npos) << r.error().message;
  }
  // The options in any order, after the heuristics.
  auto t = parse_search("gbfs(hff(), lmcount(), types=on, cost=one)");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->heuristics.size(), 2u);
  EXPECT_EQ(t->types, std::optional<bool>(true));
  EXPECT_EQ(t->cost, CostType::kOne);
  auto u = parse_search("ehc(hff(), cost=one, types=off)");
  ASSERT_TRUE(u.ok()) << u.error().message;
  EXPECT_EQ(u->types, std::optional<bool>(false));
  EXPECT_FALSE(parse_search("gbfs(hff())")->types.has_value());
  for (const char* bad : {"astar(lmcut(), types=on)", "gbfs(hff(), types=maybe)", "gbfs(types=on)"}) {
    auto r = parse_search(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("types="), std::string::npos) << r.error().message;
  }
  EXPECT_FALSE(parse_search("gbfs(hff(), depth=3)").ok());
}

TEST(Costs, FractionalCostsAreCountedInThousandthsAtMost) {
  const char* domain =
      "(define (domain f) (:requirements :strips :action-costs) (:predicates (s0) (s1) (s2))"
      " (:functions (total-cost) - number)"
      " (:action a :parameters () :precondition (s0) :effect (and (s1) (not (s0)) (increase (total-cost) 0.25)))"
      " (:action b :parameters () :precondition (s1) :effect (and (s2) (not (s1)) (increase (total-cost) 0.5)))"
      " (:action c :parameters () :precondition (s0) :effect (and (s2) (not (s0)) (increase (total-cost) 1))))";
  const char* problem = "(define (problem f1) (:domain f) (:init (s0)) (:goal (s2)) (:metric minimize (total-cost)))";
  auto task = load(domain, problem);
  ASSERT_TRUE(task);
  EXPECT_EQ(task->cost_scale, 100);
  PlanResult r = plan_with(*task, "astar(lmcut())");
  ASSERT_TRUE(r.solved());
  EXPECT_DOUBLE_EQ(task->cost(r.plan), 0.75);
}

// A random STRIPS task with costs 0..4 an action (seeded, so reproducible).
std::pair<std::string, std::string> random_task(std::mt19937& rng) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  auto atom = [&](bool vars, int n) {
    const int p = pick(4);
    auto arg = [&] { return (vars ? "?v" : "o") + std::to_string(pick(n)); };
    return p < 2 ? "(p" + std::to_string(p) + " " + arg() + ")" : "(q" + std::to_string(p - 2) + " " + arg() + " " + arg() + ")";
  };
  std::string d = "(define (domain r) (:requirements :strips :negative-preconditions :action-costs)"
                  " (:predicates (p0 ?a) (p1 ?a) (q0 ?a ?b) (q1 ?a ?b)) (:functions (total-cost) - number)";
  const int actions = 2 + pick(3);
  for (int a = 0; a < actions; ++a) {
    const int params = 1 + pick(2);
    d += " (:action a" + std::to_string(a) + " :parameters (";
    for (int v = 0; v < params; ++v) d += " ?v" + std::to_string(v);
    d += ") :precondition (and";
    for (int k = 0, n = 1 + pick(2); k < n; ++k) d += pick(5) == 0 ? " (not " + atom(true, params) + ")" : " " + atom(true, params);
    d += ") :effect (and";
    for (int k = 0, n = 1 + pick(3); k < n; ++k) d += pick(3) == 0 ? " (not " + atom(true, params) + ")" : " " + atom(true, params);
    d += " (increase (total-cost) " + std::to_string(pick(5)) + ")))";
  }
  d += ")";
  const int objects = 2 + pick(2);
  std::string p = "(define (problem r1) (:domain r) (:objects";
  for (int o = 0; o < objects; ++o) p += " o" + std::to_string(o);
  p += ") (:init";
  for (int k = 0, n = 1 + pick(4); k < n; ++k) p += " " + atom(false, objects);
  p += ") (:goal (and";
  for (int k = 0, n = 1 + pick(3); k < n; ++k) p += " " + atom(false, objects);
  p += ")) (:metric minimize (total-cost)))";
  return {d, p};
}

TEST(Costs, AStarMatchesExhaustiveUniformCostSearchOnRandomTasks) {
  std::mt19937 rng(20261221);
  int solvable = 0, checked = 0;
  for (int i = 0; i < 500; ++i) {
    auto [d, p] = random_task(rng);
    auto task = load(d, p);
    if (!task || !diagnose(*task).empty()) continue;
    const long long want = cheapest_cost(*task);
    if (want == -2) continue;  // too large to enumerate
    ++checked;
    for (const char* search : {"astar(lmcut())", "astar(hmax())", "astar(blind())"}) {
      for (Engine e : {Engine::kGrounded, Engine::kLifted}) {
        PlanResult r = plan_with(*task, search, e);
        if (want < 0) {
          EXPECT_EQ(r.status, PlanStatus::kUnsolvable) << search << "\n" << d << "\n" << p;
          continue;
        }
        ASSERT_TRUE(r.solved()) << search << "\n" << d << "\n" << p;
        EXPECT_TRUE(validate_transitions(*task, r.plan).valid);
        EXPECT_EQ(task->search_cost(r.plan), want) << search << " " << to_string(e) << "\n" << d << "\n" << p;
      }
    }
    if (want >= 0) {
      ++solvable;
      // The satisficing searches' plans are valid and cost at least the optimum.
      for (const char* search : {"gbfs(hff(), lmcount())", "gbfs(hadd(), cost=plusone)", "ehc(hff(), cost=one)"}) {
        PlanResult r = plan_with(*task, search);
        ASSERT_TRUE(r.solved()) << search << "\n" << d << "\n" << p;
        EXPECT_GE(task->search_cost(r.plan), want) << search;
      }
    }
  }
  EXPECT_GT(checked, 250) << solvable << " solvable";
  EXPECT_GT(solvable, 80) << checked << " checked";  // the generator must give enough solvable tasks to mean something
}

// Fast Downward's A* with LM-cut on IPC instances with costs (REFERENCE.tsv):
// the same optimal costs, on the instances it solved quickly.
TEST(Costs, OptimalCostsAgreeWithFastDownwardOnIpcInstances) {
  const std::filesystem::path ipc = std::filesystem::path(ATOMPLAN_SHARED_DIR) / "benchmarks" / "ipc";
  std::ifstream in(ipc / "REFERENCE.tsv");
  if (!in) GTEST_SKIP() << "no " << (ipc / "REFERENCE.tsv") << ": ../shared is absent";
  std::string line;
  std::vector<std::string> header;
  int compared = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
    if (header.empty()) {
      header = f;
      continue;
    }
    auto col = [&](const std::string& name) -> std::string {
      for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) {
        if (header[i] == name) return f[i];
      }
      return "";
    };
    if (col("lmcut_solved") != "1" || std::stod(col("lmcut_seconds")) > 1.0) continue;
    const std::filesystem::path dir = ipc / col("domain");
    std::filesystem::path domain = dir / "domain.pddl";
    if (!std::filesystem::exists(domain)) continue;  // a domain file per problem: not in this test
    auto read = [](const std::filesystem::path& p) {
      std::ifstream s(p);
      return std::string(std::istreambuf_iterator<char>(s), {});
    };
    auto task = load(read(domain), read(dir / col("problem")));
    ASSERT_TRUE(task) << col("domain") << " " << col("problem");
    PlanRequest r;
    r.alias = "optimal";
    r.seconds = 20;
    PlanResult res = plan(*task, r);
    ASSERT_TRUE(res.solved()) << col("domain") << " " << col("problem");
    EXPECT_EQ(cost_text(task->cost(res.plan)), col("lmcut_cost")) << col("domain") << " " << col("problem");
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

}  // namespace
}  // namespace atomplan::planner
