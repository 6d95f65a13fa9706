// The heuristic searches on the grounded engine: A* with admissible
// heuristics (LM-cut, h_max), greedy best-first, FF's hill-climbing,
// shortening and polishing, anytime search, dead ends.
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
// A* with an admissible heuristic finds plans as short as breadth-first
// search; h_max expands fewer states than blind search.
TEST(HeuristicSearch, AStarIsOptimal) {
  for (const char* p : {"probBLOCKS-4-0.pddl", "probBLOCKS-5-1.pddl", "probBLOCKS-6-2.pddl"}) {
    auto task = blocks(p);
    ASSERT_TRUE(task);
    SearchRun base = bfs(*task);
    SearchRun hmax = best_first(*task, BestFirstSearch::Kind::kAStar, "hmax");
    SearchRun blind = best_first(*task, BestFirstSearch::Kind::kAStar, "blind");
    ASSERT_EQ(hmax.status, SearchStatus::kSolved) << p;
    EXPECT_EQ(hmax.plan.size(), base.plan.size()) << p;
    EXPECT_EQ(blind.plan.size(), base.plan.size()) << p;
    EXPECT_LE(hmax.stats.expanded, blind.stats.expanded) << p;
    EXPECT_TRUE(valid(*task, hmax.plan)) << p;
  }
}

// LM-cut keeps working arrays between calls (costs, marks, the lists of
// operators by chosen precondition): its value must still depend on the state
// alone, whatever was computed before.
TEST(HeuristicSearch, LmCutDependsOnTheStateAlone) {
  auto task = blocks("probBLOCKS-9-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  const GroundedTask& gt = *g.value();
  auto forward = make_heuristic("lmcut", gt), backward = make_heuristic("lmcut", gt);
  ASSERT_TRUE(forward.ok() && backward.ok());
  std::vector<std::vector<std::uint64_t>> walk{gt.pack(task->initial)};
  std::mt19937 rng(5);
  std::vector<std::uint32_t> ops;
  std::vector<std::uint64_t> next(gt.words());
  for (int i = 0; i < 300; ++i) {
    gt.applicable_operators(walk.back().data(), ops);
    ASSERT_FALSE(ops.empty());
    gt.apply(ops[rng() % ops.size()], walk.back().data(), next.data());
    walk.push_back(next);
  }
  std::vector<int> there, back(walk.size());
  for (const auto& s : walk) there.push_back(forward.value()->compute(s.data()));
  for (std::size_t i = walk.size(); i-- > 0;) back[i] = backward.value()->compute(walk[i].data());
  EXPECT_EQ(there, back);
  EXPECT_GT(*std::max_element(there.begin(), there.end()), 10);  // not trivially zero
}

// Incremental LM-cut (compute_child: the parent's landmarks that the
// applied operator is not in, then cuts for the rest) is admissible: along
// random walks of probBLOCKS-7-0, every state's h is at most its true
// distance (A* with h_max from that state); it differs from LM-cut from
// scratch on some states (it is the parent's landmarks that are reused),
// and forget() lets a state's landmarks go.
TEST(HeuristicSearch, IncrementalLmCutIsAdmissibleAlongRandomWalks) {
  auto task = blocks("probBLOCKS-7-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  GroundedTask& gt = *g.value();
  auto incremental = make_heuristic("lmcut", gt), scratch = make_heuristic("lmcut", gt);
  ASSERT_TRUE(incremental.ok() && scratch.ok());
  Heuristic& inc = *incremental.value();
  std::mt19937 rng(11);
  std::vector<std::uint32_t> ops;
  int differ = 0, checked = 0;
  std::uint32_t id = 0;
  for (int walk = 0; walk < 6; ++walk) {
    std::vector<std::uint64_t> s = gt.pack(task->initial), next(gt.words());
    std::uint32_t parent = id++;
    int h = inc.compute_for(parent, s.data());
    for (int step = 0; step < 12; ++step) {
      gt.applicable_operators(s.data(), ops);
      ASSERT_FALSE(ops.empty());
      const std::uint32_t o = ops[rng() % ops.size()];
      gt.apply(o, s.data(), next.data());
      const std::uint32_t child = id++;
      h = inc.compute_child(parent, o, child, next.data());
      inc.forget(parent);
      const int fresh = scratch.value()->compute(next.data());
      differ += h != fresh ? 1 : 0;
      if (step % 3 == 2) {  // the true distance, by A* with h_max from this state
        BestFirstSearch exact(*task, std::make_unique<GroundedSpace>(*task, gt, nullptr, next), {},
                              BestFirstSearch::Kind::kAStar, std::move(make_heuristic("hmax", gt).value()));
        ASSERT_EQ(exact.run(), SearchStatus::kSolved);
        EXPECT_LE(h, static_cast<int>(exact.plan().size())) << "walk " << walk << " step " << step;
        ++checked;
      }
      s = next;
      parent = child;
    }
    const std::size_t kept = inc.bytes();
    inc.forget(parent);
    EXPECT_LT(inc.bytes(), kept);  // the last state's landmarks let go
  }
  EXPECT_EQ(checked, 24);
  EXPECT_GT(differ, 0);  // the landmarks reused are the parent's, not the state's own cuts
}

// LM-cut is admissible (never above the true distance, checked along optimal
// plans), dominates h_max, and A* with it stays optimal with fewer expansions.
TEST(HeuristicSearch, LmCutIsAdmissibleAndStrongerThanHmax) {
  for (const char* p : {"probBLOCKS-4-0.pddl", "probBLOCKS-5-1.pddl", "probBLOCKS-6-2.pddl", "probBLOCKS-7-0.pddl"}) {
    auto task = blocks(p);
    ASSERT_TRUE(task);
    auto g = GroundedTask::ground(*task);
    ASSERT_TRUE(g.ok());
    SearchRun base = bfs(*task);
    ASSERT_EQ(base.status, SearchStatus::kSolved);
    auto lmcut = make_heuristic("lmcut", *g.value());
    auto hmax = make_heuristic("hmax", *g.value());
    ASSERT_TRUE(lmcut.ok() && hmax.ok());
    EXPECT_TRUE(lmcut.value()->admissible());
    // Along the optimal plan: h(s) <= remaining steps, and hmax <= lmcut.
    std::vector<std::uint64_t> s = g.value()->pack(task->initial), next(s.size());
    bool stronger_somewhere = false;
    for (std::size_t i = 0; i <= base.plan.size(); ++i) {
      int lc = lmcut.value()->compute(s.data());
      int hm = hmax.value()->compute(s.data());
      EXPECT_LE(lc, static_cast<int>(base.plan.size() - i)) << p << " step " << i;
      EXPECT_GE(lc, hm) << p << " step " << i;
      stronger_somewhere = stronger_somewhere || lc > hm;
      if (i == base.plan.size()) {
        EXPECT_EQ(lc, 0) << p;
        break;
      }
      const Transition& t = base.plan[i];
      const Operator* op = nullptr;
      for (const Operator& o : g.value()->operators()) {
        if (o.action == t.action && o.values == t.values) op = &o;
      }
      ASSERT_NE(op, nullptr);
      ASSERT_TRUE(g.value()->applicable(*op, s.data()));
      g.value()->apply(*op, s.data(), next.data());
      s = next;
    }
    EXPECT_TRUE(stronger_somewhere) << p;
    SearchRun a = best_first(*task, BestFirstSearch::Kind::kAStar, "lmcut");
    SearchRun b = best_first(*task, BestFirstSearch::Kind::kAStar, "hmax");
    ASSERT_EQ(a.status, SearchStatus::kSolved) << p;
    EXPECT_EQ(a.plan.size(), base.plan.size()) << p;
    EXPECT_LE(a.stats.expanded, b.stats.expanded) << p;
    EXPECT_TRUE(valid(*task, a.plan)) << p;
  }
}

TEST(HeuristicSearch, GreedySearchFindsValidPlansFast) {
  auto task = blocks("probBLOCKS-10-0.pddl");
  ASSERT_TRUE(task);
  SearchRun ff = best_first(*task, BestFirstSearch::Kind::kGreedy, "hff");
  ASSERT_EQ(ff.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, ff.plan));
  EXPECT_GE(ff.plan.size(), 34u);  // the optimum is 34
  SearchRun add = best_first(*task, BestFirstSearch::Kind::kGreedy, "hadd");
  ASSERT_EQ(add.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, add.plan));
}

// Greedy search is lazy, as LAMA's: successors wait in the open lists as
// (parent, operator) and become states only when taken, so it stores the
// states it expanded (and the goal), not every one it generated.
TEST(HeuristicSearch, GreedySearchStoresOnlyTheStatesItExpands) {
  auto task = benchmark_task("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track2/probblocks-30-1.pddl");
  ASSERT_TRUE(task);
  SearchRun ff = best_first(*task, BestFirstSearch::Kind::kGreedy, "hff");
  ASSERT_EQ(ff.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, ff.plan));
  EXPECT_EQ(ff.stats.states, ff.stats.expanded + 1);  // + the goal, seen when generated
  EXPECT_GT(ff.stats.generated, 3 * ff.stats.states);
  EXPECT_EQ(ff.stats.evaluated, ff.stats.expanded);  // each state evaluated once, when expanded
}

TEST(HeuristicSearch, HillClimbingSolvesWhatFfDoesNot) {
  // FF itself finds no plan for probBLOCKS-15-0 (REFERENCE.md); the
  // hill-climbing falls back to greedy search where it gets stuck.
  for (const char* p : {"probBLOCKS-10-0.pddl", "probBLOCKS-15-0.pddl"}) {
    auto task = blocks(p);
    ASSERT_TRUE(task);
    SearchRun r = configured(*task, "ehc(hff())");
    ASSERT_EQ(r.status, SearchStatus::kSolved) << p;
    EXPECT_TRUE(valid(*task, r.plan)) << p;
  }
}

TEST(HeuristicSearch, ShorteningKeepsPlansValidAndRemovesDetours) {
  auto task = blocks("probBLOCKS-12-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  SearchRun r = best_first(*task, BestFirstSearch::Kind::kGreedy, "hff");
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  std::vector<Transition> shorter = shorten_plan(*g.value(), *task, r.plan);
  EXPECT_LE(shorter.size(), r.plan.size());
  EXPECT_GE(shorter.size(), 34u);  // the optimum
  EXPECT_TRUE(valid(*task, shorter));
  // A detour (an action and its inverse) put in front of an optimal plan is removed.
  auto small = blocks("probBLOCKS-4-0.pddl");
  ASSERT_TRUE(small);
  auto gs = GroundedTask::ground(*small);
  SearchRun base = bfs(*small);
  ASSERT_EQ(base.status, SearchStatus::kSolved);
  const std::vector<std::uint64_t> init = gs.value()->pack(small->initial);
  std::vector<std::uint64_t> mid(init.size()), back_to(init.size());
  const auto& ops = gs.value()->operators();
  const Operator* there = nullptr;
  const Operator* back = nullptr;
  for (const Operator& o : ops) {
    if (there || !gs.value()->applicable(o, init.data())) continue;
    gs.value()->apply(o, init.data(), mid.data());
    for (const Operator& p : ops) {
      if (!gs.value()->applicable(p, mid.data())) continue;
      gs.value()->apply(p, mid.data(), back_to.data());
      if (back_to == init) there = &o, back = &p;
    }
  }
  ASSERT_TRUE(there && back);
  std::vector<Transition> longer{Transition{there->action, there->values}, Transition{back->action, back->values}};
  longer.insert(longer.end(), base.plan.begin(), base.plan.end());
  ASSERT_TRUE(valid(*small, longer));
  std::vector<Transition> cut = shorten_plan(*gs.value(), *small, longer);
  EXPECT_EQ(cut.size(), base.plan.size());
  EXPECT_TRUE(valid(*small, cut));
}

// The bounded A* finds the optimum below a satisficing plan, and proves a
// shortest plan shortest.

TEST(HeuristicSearch, PolishingFindsAShortestPlanOrProvesThereIsNone) {
  auto task = blocks("probBLOCKS-6-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  auto climb = hill_climbing(*task, *g.value(), {});  // FF's agenda: 20 steps
  SearchRun greedy{climb->run(), climb->plan(), climb->statistics()};
  SearchRun optimum = bfs(*task);
  ASSERT_EQ(greedy.status, SearchStatus::kSolved);
  ASSERT_EQ(optimum.status, SearchStatus::kSolved);
  ASSERT_GT(greedy.plan.size(), optimum.plan.size());
  Polished p = polish_plan(*g.value(), *task, greedy.plan, 30);
  EXPECT_TRUE(p.optimal);
  EXPECT_EQ(p.plan.size(), optimum.plan.size());
  EXPECT_TRUE(valid(*task, p.plan));
  Polished same = polish_plan(*g.value(), *task, optimum.plan, 30);
  EXPECT_TRUE(same.optimal);
  EXPECT_EQ(same.plan, optimum.plan);
  // Out of budget: the plan comes back unchanged, unproven.
  Polished early = polish_plan(*g.value(), *task, greedy.plan, 30, nullptr, 1);
  EXPECT_FALSE(early.optimal);
  EXPECT_EQ(early.plan, greedy.plan);
}

TEST(HeuristicSearch, AnytimeKeepsTheBestPlanAtTheLimit) {
  auto task = blocks("probBLOCKS-7-0.pddl");
  ASSERT_TRUE(task);
  SearchRun r = configured(*task, "anytime(hff())", SearchLimits{20, std::size_t{1} << 30, -1});
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, r.plan));
  EXPECT_GE(r.plan.size(), 20u);  // the optimum
  // A tiny expansion limit still ends with the first plan, not with nothing.
  SearchRun early = configured(*task, "anytime(hff())", SearchLimits{60, std::size_t{1} << 30, 400});
  EXPECT_EQ(early.status, SearchStatus::kSolved);
  EXPECT_TRUE(valid(*task, early.plan));
  EXPECT_LE(r.plan.size(), early.plan.size());
}

// The landmarks of stacking: every goal, and what all first achievers of a
// landmark share (holding the block, the target clear, the hand empty).
// With the goal orderings as reasonable orderings (LAMA's), stacking d on c
// before c is on b earns nothing, while stacking b on a (the bottom of the
// goal tower) is progress.
// FF's goal agenda builds towers from the bottom: on(b, a) before on(c, b)
// before on(d, c), since stacking onto a block ends its being clear, which
// moving that block needs.
// The goal tower c-a-b is built on b, which sits on c: FF's agenda puts a on
// b first, and c is then buried. The landmarks of the start state see that
// c must be clear (b taken off it) before a goes onto b, which ends b's
// being clear; the climb reaches clear(c) first and plans the shortest way.
// bw4-100-s1: the base of a 37-block goal tower sits on two blocks, the
// lower of which goes on top of that tower. With FF's agenda the climb
// builds the tower and then sits at h = 39 (FF and lama-first find no plan
// within a minute either); with landmarks it frees the blocks first.
TEST(HeuristicSearch, HillClimbingWithLandmarksSolvesAHundredBlocks) {
  climb_solves_without_falling_back("generated-bw4ops/domain.pddl", "generated-bw4ops/bw4-100-s1.pddl",
                                    landmark_climbing);
}

TEST(HeuristicSearch, HillClimbingFollowsTheGoalAgenda) {
  auto task = benchmark_task("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track2/probblocks-50-0.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  auto made = hill_climbing(*task, *g.value(), {});
  HillClimbing& ehc = *made;
  EXPECT_GT(ehc.agenda_entries(), 1u);
  ASSERT_EQ(ehc.run(), SearchStatus::kSolved);
  EXPECT_FALSE(ehc.fell_back());
  EXPECT_TRUE(valid(*task, ehc.plan()));
  EXPECT_LE(ehc.plan().size(), 200u);  // FF: 172; greedy search without the agenda: ~700 before shortening
}

// probblocks-44-0: on the way to the 16th agenda entry the climb meets a
// plateau wider than its breadth-first budget (the goal tower's base sits on
// blocks the tower needs); best-first over the plateau gets off it, where
// the fallback from the start did not within a minute.
TEST(HeuristicSearch, HillClimbingCrossesAWidePlateauBestFirst) {
  climb_solves_without_falling_back("ipc2000-blocks/domain.pddl", "ipc2000-blocks/track2/probblocks-44-0.pddl",
                                    hill_climbing);
}

TEST(HeuristicSearch, RelaxedUnreachableGoalsAreDeadEnds) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/rooms-domain.pddl",
                             std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/pddl/rooms-problem.pddl");
  ASSERT_TRUE(top.ok());
  auto task = make_task(std::move(kb), top.value()).value();
  auto g = GroundedTask::ground(*task);
  auto h = make_heuristic("hmax", *g.value());
  ASSERT_TRUE(h.ok());
  std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  EXPECT_GT(h.value()->compute(init.data()), 0);
  EXPECT_FALSE(make_heuristic("hgoodluck", *g.value()).ok());
}



}  // namespace
}  // namespace atomplan::planner
