// Landmarks (back-chaining, the landmark count) and FF's goal agenda, with
// the landmarks that order it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "atomese/writer.h"
#include "atomplan/planner.h"
#include "pddl/pddl.h"
#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/landmark_count.h"
#include "planner/heuristics/registry.h"
#include "planner/landmarks/goal_agenda.h"
#include "planner/landmarks/landmark_graph.h"
#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/plan_shortening.h"
#include "planner/search/registry.h"
#include "planner/task/task.h"
#include "planner/task/validate.h"
#include "search_helpers.h"

namespace atomplan::planner {
namespace {

using namespace testing;  // NOLINT: the search tests' helpers

TEST(Landmarks, BackChainingFindsSharedPreconditions) {
  auto task = blocks("probBLOCKS-4-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  LandmarkGraph lg = LandmarkGraph::find(*g.value(), init.data());
  std::set<std::string> names;
  for (std::uint32_t f : lg.facts) names.insert(atomese::write_compact(*task->kb, g.value()->fact(f)));
  for (std::uint32_t f : g.value()->goal_facts()) {
    EXPECT_TRUE(names.contains(atomese::write_compact(*task->kb, g.value()->fact(f))));
  }
  EXPECT_GT(lg.facts.size(), g.value()->goal_facts().size());
  auto has = [&](const std::string& pred, const std::string& arg) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) {
      return n.find("\"" + pred + "\"") != std::string::npos && n.find("\"" + arg + "\"") != std::string::npos;
    });
  };
  // probBLOCKS-4-0's goal stacks d on c, c on b, b on a: d must be held.
  EXPECT_TRUE(has("holding", "d"));
  for (std::size_t i = 0; i < lg.facts.size(); ++i) {
    for (std::uint32_t p : lg.parents[i]) EXPECT_NE(p, i);
  }
}

TEST(Landmarks, CountFallsToZeroAlongAPlanAndGuidesGreedySearch) {
  auto task = blocks("probBLOCKS-6-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  SearchRun base = bfs(*task);
  ASSERT_EQ(base.status, SearchStatus::kSolved);
  LandmarkCount lm(*g.value());
  std::vector<std::uint64_t> s = g.value()->pack(task->initial), next(s.size());
  lm.on_initial(0, s.data());
  const int h0 = lm.compute_for(0, s.data());
  EXPECT_GT(h0, 0);
  std::uint32_t id = 0;
  for (const Transition& t : base.plan) {
    const Operator* op = nullptr;
    for (const Operator& o : g.value()->operators()) {
      if (o.action == t.action && o.values == t.values) op = &o;
    }
    ASSERT_NE(op, nullptr);
    g.value()->apply(*op, s.data(), next.data());
    lm.on_reach(id, id + 1, true, next.data());
    ++id;
    s = next;
  }
  EXPECT_EQ(lm.compute_for(id, s.data()), 0);  // at the goal every landmark is accepted and true
  SearchRun r = configured(*task, "gbfs(hff(), lmcount())");
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, r.plan));
  SearchRun alone = configured(*task, "gbfs(lmcount())");
  ASSERT_EQ(alone.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, alone.plan));
  // Path-dependent: refused where the search does not report paths.
  LiftedSuccessorGenerator lifted(*task);
  EXPECT_FALSE(make_search(parse_search("astar(lmcount())").value(), {*task, g.value().get(), &lifted, nullptr, {}}).ok());
}

TEST(Landmarks, AGoalReachedBeforeTheGoalsUnderItIsNotAccepted) {
  auto task = blocks("probBLOCKS-4-0.pddl");  // all on the table; goal: d on c, c on b, b on a
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  const GroundedTask& gt = *g.value();
  auto op = [&](const std::string& action, const std::vector<std::string>& args) -> const Operator& {
    for (const Operator& o : gt.operators()) {
      const Action& a = task->actions[static_cast<std::size_t>(o.action)];
      std::vector<Handle> vals = task->step_args(a, o.values);
      bool same = a.name == action && vals.size() == args.size();
      for (std::size_t i = 0; same && i < args.size(); ++i) same = task->kb->name(vals[i]) == args[i];
      if (same) return o;
    }
    ADD_FAILURE() << "no operator " << action;
    return gt.operators()[0];
  };
  int h0 = 0;
  auto h_after = [&](const std::string& x, const std::string& y) {
    LandmarkCount lm(gt);
    std::vector<std::uint64_t> s = gt.pack(task->initial), held(s.size()), stacked(s.size());
    lm.on_initial(0, s.data());
    h0 = lm.compute_for(0, s.data());
    gt.apply(op("pick-up", {x}), s.data(), held.data());
    lm.on_reach(0, 1, true, held.data());
    gt.apply(op("stack", {x, y}), held.data(), stacked.data());
    lm.on_reach(1, 2, true, stacked.data());
    return lm.compute_for(2, stacked.data());
  };
  // b on a: holding b and the goal accepted.
  const int ba = h_after("b", "a");
  EXPECT_EQ(ba, h0 - 2);
  // d on c: the goal is not accepted (c is not on b yet), so d must be held
  // again, and c must be clear again (to be moved onto b): worse than before.
  const int dc = h_after("d", "c");
  EXPECT_EQ(dc, h0 + 1);
}

TEST(GoalAgenda, OrdersATowerBottomUp) {
  auto task = blocks("probBLOCKS-4-0.pddl");  // goal: d on c, c on b, b on a
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  std::vector<std::vector<std::uint32_t>> agenda = goal_agenda(*g.value());
  ASSERT_EQ(agenda.size(), 3u);
  std::vector<std::string> order;
  for (const auto& entry : agenda) {
    ASSERT_EQ(entry.size(), 1u);
    order.push_back(atomese::write_compact(*task->kb, g.value()->fact(entry[0])));
  }
  auto on = [](const char* x, const char* y) {
    return std::string("(EvaluationLink (PredicateNode \"on\") (ListLink (ConceptNode \"") + x +
           "\") (ConceptNode \"" + y + "\")))";
  };
  EXPECT_EQ(order, (std::vector<std::string>{on("b", "a"), on("c", "b"), on("d", "c")}));
}

TEST(GoalAgenda, IndependentGoalsShareAnEntryAndEveryGoalIsInOne) {
  // bw4-20-s1's goal has several towers: their bottom goals come first, together.
  auto task = benchmark_task("generated-bw4ops/domain.pddl", "generated-bw4ops/bw4-20-s1.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  std::vector<std::vector<std::uint32_t>> agenda = goal_agenda(*g.value());
  std::vector<std::uint32_t> all;
  for (const auto& entry : agenda) all.insert(all.end(), entry.begin(), entry.end());
  std::sort(all.begin(), all.end());
  std::vector<std::uint32_t> goals = g.value()->goal_facts();
  std::sort(goals.begin(), goals.end());
  EXPECT_EQ(all, goals);
  EXPECT_GT(agenda.size(), 1u);
  EXPECT_LT(agenda.size(), goals.size());
  // A goal with variables has no agenda.
  auto varied = load_task({std::string(ATOMPLAN_SOURCE_DIR) + "/domains/manipulation.scm",
                           std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/variable-goal.scm"});
  ASSERT_TRUE(varied.ok());
  auto gv = GroundedTask::ground(*varied.value());
  ASSERT_TRUE(gv.ok());
  ASSERT_FALSE(gv.value()->goal_is_ground());
  EXPECT_TRUE(goal_agenda(*gv.value()).empty());
}

TEST(GoalAgenda, LandmarksFreeTheBlockUnderATowersBase) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, bench("ipc2000-blocks/domain.pddl"),
                             std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/tower-on-a-needed-block.pddl");
  ASSERT_TRUE(top.ok()) << top.error().to_string();
  auto task = make_task(std::move(kb), top.value());
  ASSERT_TRUE(task.ok());
  auto g = GroundedTask::ground(*task.value());
  ASSERT_TRUE(g.ok());
  GroundedTask& gt = *g.value();
  auto name = [&](std::uint32_t f) { return atomese::write_compact(*task.value()->kb, gt.fact(f)); };
  auto fact = [](const char* p, std::vector<const char*> args) {
    std::string s = std::string("(EvaluationLink (PredicateNode \"") + p + "\") (ListLink";
    for (const char* a : args) s += std::string(" (ConceptNode \"") + a + "\")";
    return s + "))";
  };
  // FF's agenda: on(a, b), then on(c, a).
  std::vector<std::vector<std::uint32_t>> plain = goal_agenda(gt);
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(name(plain[0].at(0)), fact("on", {"a", "b"}));
  // With landmarks: an entry before on(a, b) has clear(c) among its landmarks.
  const std::vector<std::uint64_t> init = gt.pack(task.value()->initial);
  Agenda agenda = landmark_agenda(gt, LandmarkGraph::find(gt, init.data()), init.data());
  ASSERT_EQ(agenda.goals.size(), agenda.landmarks.size());
  std::size_t clear_c = agenda.goals.size(), on_ab = agenda.goals.size(), on_ca = agenda.goals.size();
  std::vector<std::uint32_t> goals;
  for (std::size_t e = 0; e < agenda.goals.size(); ++e) {
    for (std::uint32_t f : agenda.goals[e]) {
      goals.push_back(f);
      if (name(f) == fact("on", {"a", "b"})) on_ab = e;
      if (name(f) == fact("on", {"c", "a"})) on_ca = e;
    }
    for (std::uint32_t f : agenda.landmarks[e]) {
      EXPECT_FALSE((init[f / 64] >> (f % 64)) & 1U) << name(f) << " holds at the start";
      if (name(f) == fact("clear", {"c"})) clear_c = e;
    }
  }
  std::sort(goals.begin(), goals.end());
  std::vector<std::uint32_t> all = gt.goal_facts();
  std::sort(all.begin(), all.end());
  EXPECT_EQ(goals, all);  // every goal in one entry
  ASSERT_LT(on_ca, agenda.goals.size());
  EXPECT_LT(clear_c, on_ab);
  EXPECT_LT(on_ab, on_ca);
  // The climb over it: the shortest plan (6 steps), found without detours.
  auto ehc = landmark_climbing(*task.value(), gt, {});
  ASSERT_EQ(ehc->run(), SearchStatus::kSolved);
  EXPECT_FALSE(ehc->fell_back());
  EXPECT_TRUE(valid(*task.value(), ehc->plan()));
  EXPECT_EQ(ehc->plan().size(), 6u);
}

}  // namespace
}  // namespace atomplan::planner
