// The heuristic searches on the one successor interface (StateSpace): on toy
// models (explicit graphs with a heuristic table), where what each algorithm
// must do can be seen by hand, and on the lifted engine against the grounded
// one.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

#include "pddl/pddl.h"
#include "atomplan/planner.h"
#include "planner/heuristics/registry.h"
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
#include "planner/task/validate.h"
#include "util/chunked_vector.h"

namespace atomplan::planner {
namespace {

// A graph as a state space: states are nodes, operator e is edge e (its
// transition: action e, no values); facts() of a node has the bit of its
// node alone, so a heuristic can read which node it is given.
class Graph : public StateSpace {
 public:
  Graph(int nodes, std::vector<std::pair<int, int>> edges, std::vector<int> goals, int from = 0)
      : nodes_(nodes), edges_(std::move(edges)), goals_(std::move(goals)), from_(from) {}
  void start() override {
    if (node_.empty()) add(from_, 0, 0);
  }
  std::size_t size() const override { return node_.size(); }
  std::size_t words() const override { return static_cast<std::size_t>(nodes_ + 63) / 64; }
  const std::uint64_t* facts(std::uint32_t id) override { return bits_[id].data(); }
  bool is_goal(std::uint32_t id) override { return goal(node_[id]); }
  void applicable(std::uint32_t id, std::vector<std::uint32_t>& out) override {
    out.clear();
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      if (edges_[e].first == node_[id]) out.push_back(e);
    }
  }
  void generate(std::uint32_t, std::uint32_t op) override { pending_ = edges_[op].second; }
  bool pending_is_goal() override { return goal(pending_); }
  std::pair<std::uint32_t, bool> insert_pending(std::uint32_t parent, std::uint32_t op) override {
    auto it = id_.find(pending_);
    if (it != id_.end()) return {it->second, false};
    return {add(pending_, parent, op), true};
  }
  std::uint32_t parent(std::uint32_t id) const override { return link_[id].first; }
  void set_parent(std::uint32_t id, std::uint32_t parent, std::uint32_t op) override { link_[id] = {parent, op}; }
  std::vector<Transition> path(std::uint32_t id) const override {
    std::vector<Transition> p;
    for (; id != 0; id = link_[id].first) p.insert(p.begin(), Transition{static_cast<int>(link_[id].second), {}});
    return p;
  }
  std::unique_ptr<StateSpace> fork(std::uint32_t id) override {
    ++forks;
    return std::make_unique<Graph>(nodes_, edges_, goals_, node_[id]);
  }
  std::size_t bytes() const override { return node_.size() * 64; }

  // The nodes a plan of edges visits from node `from`.
  std::vector<int> walk(const std::vector<Transition>& plan, int from = 0) const {
    std::vector<int> at{from};
    for (const Transition& t : plan) {
      const auto& e = edges_[static_cast<std::size_t>(t.action)];
      EXPECT_EQ(e.first, at.back()) << "edge " << t.action << " does not leave node " << at.back();
      at.push_back(e.second);
    }
    return at;
  }
  static inline int forks = 0;

 private:
  bool goal(int n) const { return std::find(goals_.begin(), goals_.end(), n) != goals_.end(); }
  std::uint32_t add(int n, std::uint32_t parent, std::uint32_t op) {
    const auto id = static_cast<std::uint32_t>(node_.size());
    node_.push_back(n);
    link_.emplace_back(parent, op);
    bits_.emplace_back(words(), 0);
    bits_.back()[static_cast<std::size_t>(n) / 64] |= std::uint64_t{1} << (n % 64);
    id_[n] = id;
    return id;
  }
  int nodes_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<int> goals_;
  int from_;
  std::vector<int> node_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> link_;
  std::vector<std::vector<std::uint64_t>> bits_;
  std::map<int, std::uint32_t> id_;
  int pending_ = 0;
};

// h by node from a table (kInfinity: a dead end); preferred operators by node.
class Table : public Heuristic {
 public:
  Table(std::vector<int> h, bool admissible, std::map<int, std::vector<std::uint32_t>> preferred = {})
      : h_(std::move(h)), admissible_(admissible), preferred_by_node_(std::move(preferred)) {}
  int compute(const std::uint64_t* s) override {
    ++calls;
    const int n = node(s);
    auto it = preferred_by_node_.find(n);
    preferred_ = it == preferred_by_node_.end() ? std::vector<std::uint32_t>{} : it->second;
    return h_[static_cast<std::size_t>(n)];
  }
  bool admissible() const override { return admissible_; }
  int calls = 0;

 private:
  int node(const std::uint64_t* s) const {
    for (std::size_t n = 0; n < h_.size(); ++n) {
      if ((s[n / 64] >> (n % 64)) & 1U) return static_cast<int>(n);
    }
    ADD_FAILURE() << "no node bit";
    return 0;
  }
  std::vector<int> h_;
  bool admissible_;
  std::map<int, std::vector<std::uint32_t>> preferred_by_node_;
};

// The toy models' task: an empty knowledge base (the searches count what
// they add to it against the memory limit), no actions.
const Task& no_task() {
  static const Task t = [] {
    Task empty;
    empty.kb = std::make_shared<atomspace::AtomSpace>();
    return empty;
  }();
  return t;
}

using Kind = BestFirstSearch::Kind;
constexpr int kInf = Heuristic::kInfinity;

// 0 -> 1 -> 4 (goal) is short; 0 -> 2 -> 3 -> 5 -> 4 is long (its edges
// come first), and looks better to a misleading (inadmissible) h.
std::unique_ptr<Graph> two_roads() {
  return std::make_unique<Graph>(6, std::vector<std::pair<int, int>>{{0, 2}, {2, 3}, {3, 5}, {5, 4}, {0, 1}, {1, 4}},
                                 std::vector<int>{4});
}

TEST(ToyModel, AStarFindsTheShortestRoadWhereGreedySearchFollowsTheHeuristic) {
  const std::vector<int> misleading = {3, 3, 1, 1, 0, 1};  // node 1 looks far
  {
    BestFirstSearch astar(no_task(), two_roads(), {}, Kind::kAStar, std::make_unique<Table>(
                                                                          std::vector<int>{2, 1, 1, 1, 0, 1}, true));
    ASSERT_EQ(astar.run(), SearchStatus::kSolved);
    EXPECT_EQ(two_roads()->walk(astar.plan()), (std::vector<int>{0, 1, 4}));
  }
  BestFirstSearch greedy(no_task(), two_roads(), {}, Kind::kGreedy, std::make_unique<Table>(misleading, false));
  ASSERT_EQ(greedy.run(), SearchStatus::kSolved);
  EXPECT_EQ(two_roads()->walk(greedy.plan()), (std::vector<int>{0, 2, 3, 5, 4}));
  // Weighted A* with w = 5 trusts h as greedy search does; w = 1 does not.
  BestFirstSearch weighted(no_task(), two_roads(), {}, Kind::kAStar, std::make_unique<Table>(misleading, false));
  weighted.set_weight(5);
  ASSERT_EQ(weighted.run(), SearchStatus::kSolved);
  EXPECT_EQ(weighted.plan().size(), 4U);
}

TEST(ToyModel, AStarReopensAStateReachedLaterByAShorterPath) {
  // 0 -> 1 -> 2 -> 3 -> 5 -> 6 (goal) and 0 -> 4 -> 3. h is admissible but
  // not consistent: h(4) = 3 keeps 4 waiting until 3 has been closed with
  // g = 3; then 4 reaches 3 with g = 2, and 3 must be opened again for the
  // plan to be a shortest one.
  auto space = std::make_unique<Graph>(
      7, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {0, 4}, {4, 3}, {3, 5}, {5, 6}}, std::vector<int>{6});
  BestFirstSearch astar(no_task(), std::move(space), {}, Kind::kAStar,
                        std::make_unique<Table>(std::vector<int>{1, 0, 0, 0, 3, 1, 0}, true));
  ASSERT_EQ(astar.run(), SearchStatus::kSolved);
  EXPECT_EQ(Graph(7, {{0, 1}, {1, 2}, {2, 3}, {0, 4}, {4, 3}, {3, 5}, {5, 6}}, {6}).walk(astar.plan()),
            (std::vector<int>{0, 4, 3, 5, 6}));
  EXPECT_EQ(astar.statistics().expanded, 7);  // 0, 1, 2, 3, 4, 3 again, 5
}

TEST(ToyModel, NoRoadIsUnsolvableAndADeadEndIsNeverExpanded) {
  auto closed = std::make_unique<Graph>(3, std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}, std::vector<int>{2});
  BestFirstSearch astar(no_task(), std::move(closed), {}, Kind::kAStar,
                        std::make_unique<Table>(std::vector<int>{1, 1, 0}, true));
  EXPECT_EQ(astar.run(), SearchStatus::kUnsolvable);
  EXPECT_EQ(astar.statistics().expanded, 2);
  // Node 2 proven a dead end (h = infinity): the search never expands it.
  auto roads = two_roads();
  BestFirstSearch pruned(no_task(), std::move(roads), {}, Kind::kGreedy,
                         std::make_unique<Table>(std::vector<int>{3, 1, kInf, 1, 0, 1}, false));
  ASSERT_EQ(pruned.run(), SearchStatus::kSolved);
  EXPECT_EQ(pruned.plan().size(), 2U);
  EXPECT_EQ(pruned.statistics().expanded, 2);  // 0 and 1; the goal is seen when generated
}

TEST(ToyModel, ABoundPrunesLongerPlans) {
  // Only the long road, 4 steps: a bound of 4 steps finds nothing.
  auto long_only = std::make_unique<Graph>(
      6, std::vector<std::pair<int, int>>{{0, 2}, {2, 3}, {3, 5}, {5, 4}}, std::vector<int>{4});
  BestFirstSearch bounded(no_task(), std::move(long_only), {}, Kind::kAStar,
                          std::make_unique<Table>(std::vector<int>{0, 0, 0, 0, 0, 0}, true));
  bounded.set_bound(4);
  EXPECT_EQ(bounded.run(), SearchStatus::kUnsolvable);
}

TEST(ToyModel, GreedySearchTakesPreferredOperatorsFirstOnAPlateau) {
  // A star of 20 dead-end leaves around 0 and one road 0 -> 21 -> 22 (goal),
  // all with the same h: with the road's edge preferred, the search takes
  // from the preferred list every other time and expands 0, one leaf and 21;
  // without, every leaf before 21.
  std::vector<std::pair<int, int>> edges;
  for (int leaf = 1; leaf <= 20; ++leaf) edges.emplace_back(0, leaf);
  edges.emplace_back(0, 21);
  edges.emplace_back(21, 22);
  std::vector<int> h(23, 5);
  h[22] = 0;
  auto run = [&](bool prefer) {
    std::map<int, std::vector<std::uint32_t>> preferred;
    if (prefer) preferred = {{0, {20}}, {21, {21}}};
    BestFirstSearch s(no_task(), std::make_unique<Graph>(23, edges, std::vector<int>{22}), {}, Kind::kGreedy,
                      std::make_unique<Table>(h, false, preferred));
    EXPECT_EQ(s.run(), SearchStatus::kSolved);
    EXPECT_EQ(s.plan().size(), 2U);
    return s.statistics().expanded;
  };
  EXPECT_EQ(run(true), 3);
  EXPECT_EQ(run(false), 22);
}

// From 0 (h = 10): a chain of kLength states that all look close (h = 1)
// and lead nowhere, and node kLength + 1 (h = 5), one step from the goal
// kLength + 2.
struct MisleadingChain {
  static constexpr int kLength = 3000;
  std::vector<std::pair<int, int>> edges{{0, 1}, {0, kLength + 1}, {kLength + 1, kLength + 2}};
  std::vector<int> h = std::vector<int>(kLength + 3, 1);
  MisleadingChain() {
    for (int n = 1; n < kLength; ++n) edges.emplace_back(n, n + 1);
    h[0] = 10;
    h[kLength + 1] = 5;
    h[kLength + 2] = 0;
  }
  Graph graph() const { return Graph(kLength + 3, edges, {kLength + 2}); }
  // Greedy search on it, with a type-based list or without.
  std::unique_ptr<BestFirstSearch> greedy(bool types) const {
    auto s = std::make_unique<BestFirstSearch>(no_task(), std::make_unique<Graph>(graph()), SearchLimits{}, Kind::kGreedy,
                                               std::make_unique<Table>(h, false));
    s->set_type_based(types);
    return s;
  }
};

TEST(ToyModel, TypeBasedExplorationLeavesAMisleadingRegion) {
  // From 0 (h = 10): a chain of 3,000 states that all look close (h = 1)
  // and lead nowhere, and node 3001 (h = 5), one step from the goal 3002.
  // Greedy search takes the whole chain first; with a type-based list
  // beside, a type (h, g) is drawn at random every other time, and the
  // chain's states, each a type of its own (h 1, g k), leave the start's
  // type (h 10, g 1), where 3001 waits, a fair chance: it comes out soon.
  const MisleadingChain chain;
  auto run = [&](bool types) {
    auto s = chain.greedy(types);
    EXPECT_EQ(s->run(), SearchStatus::kSolved);
    EXPECT_EQ(s->plan().size(), 2U);
    return s->statistics().expanded;
  };
  EXPECT_GE(run(false), MisleadingChain::kLength);
  EXPECT_LT(run(true), 100);
}

TEST(ToyModel, APortfolioSolvesWhatItsQuickestMemberSolves) {
  // The misleading chain of the test above: greedy search alone expands the
  // whole chain, with a type-based list it gets out within 100 expansions.
  // Side by side, a step each in turn, the portfolio ends when the second
  // does: at most twice its steps, its plan, the members' counts summed.
  constexpr int kChain = MisleadingChain::kLength;
  const MisleadingChain chain;
  std::vector<std::unique_ptr<SearchAlgorithm>> members;
  members.push_back(chain.greedy(false));
  members.push_back(chain.greedy(true));
  PortfolioSearch both(no_task(), {}, std::move(members));
  ASSERT_EQ(both.run(), SearchStatus::kSolved);
  EXPECT_EQ(both.winner(), 1);
  EXPECT_EQ(chain.graph().walk(both.plan()), (std::vector<int>{0, kChain + 1, kChain + 2}));
  EXPECT_LT(both.statistics().expanded, 200);
  EXPECT_GT(both.statistics().expanded, 2);  // both members' expansions
  // A member that proves there is no plan ends it: no road to the goal,
  // both members run dry, and the first to do so (the first to step) answers.
  std::vector<std::unique_ptr<SearchAlgorithm>> dry;
  for (int k = 0; k < 2; ++k) {
    dry.push_back(std::make_unique<BestFirstSearch>(
        no_task(), std::make_unique<Graph>(3, std::vector<std::pair<int, int>>{{0, 1}}, std::vector<int>{2}),
        SearchLimits{}, Kind::kGreedy, std::make_unique<Table>(std::vector<int>{2, 1, 0}, false)));
  }
  PortfolioSearch none(no_task(), {}, std::move(dry));
  EXPECT_EQ(none.run(), SearchStatus::kUnsolvable);
  EXPECT_EQ(none.winner(), 0);
}

TEST(ToyModel, HillClimbingClimbsAndFallsBackWhenStuck) {
  // A ladder 0 -> 1 -> 2 -> 3 (goal), h falling by one a rung, helpful edges
  // along it: three phases, one step each, no fallback.
  std::vector<std::pair<int, int>> ladder = {{0, 1}, {1, 2}, {2, 3}, {0, 4}, {4, 0}};
  auto fallback = [&](std::vector<std::pair<int, int>> edges, std::vector<int> h) {
    return std::make_unique<BestFirstSearch>(no_task(), std::make_unique<Graph>(5, edges, std::vector<int>{3}),
                                             SearchLimits{}, Kind::kGreedy, std::make_unique<Table>(h, false));
  };
  Graph::forks = 0;
  HillClimbing climb(no_task(), std::make_unique<Graph>(5, ladder, std::vector<int>{3}), {},
                     std::make_unique<Table>(std::vector<int>{3, 2, 1, 0, 5}, false,
                                             std::map<int, std::vector<std::uint32_t>>{{0, {0}}, {1, {1}}, {2, {2}}}),
                     fallback(ladder, {3, 2, 1, 0, 5}));
  ASSERT_EQ(climb.run(), SearchStatus::kSolved);
  EXPECT_FALSE(climb.fell_back());
  EXPECT_EQ(Graph(5, ladder, {3}).walk(climb.plan()), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(Graph::forks, 3);  // a phase from the start, then from 1 and from 2

  // A trap: from 0 the only better state is 1 (h = 1), a dead end with no
  // way on; the climb is stuck there and the complete search takes over
  // from the start, through 4.
  std::vector<std::pair<int, int>> trap = {{0, 1}, {0, 4}, {4, 3}};
  HillClimbing stuck(no_task(), std::make_unique<Graph>(5, trap, std::vector<int>{3}), {},
                     std::make_unique<Table>(std::vector<int>{2, 1, 9, 0, 2}, false), fallback(trap, {2, 1, 9, 0, 2}));
  ASSERT_EQ(stuck.run(), SearchStatus::kSolved);
  EXPECT_TRUE(stuck.fell_back());
  EXPECT_EQ(Graph(5, trap, {3}).walk(stuck.plan()), (std::vector<int>{0, 4, 3}));
}

// A Table whose every evaluation takes at least 100 microseconds (as h_FF on
// a large task does), so that the climb's time caps act before it runs out
// of states.
class SlowTable : public Table {
 public:
  using Table::Table;
  int compute(const std::uint64_t* s) override {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    return Table::compute(s);
  }
};

// A plateau: the chain 0 -> 1 -> ... -> 5999, h = 5 all along and each
// step helpful, so the climb never finds a better state there; the goal
// 6000 (h = 0) hangs off node 0 by an edge that is not helpful, which the
// complete fallback takes at once. How many states the climb expanded
// before it fell back tells which cap stopped it: running out of the chain
// takes 6,000 expansions (at least 0.6 s).
long long climb_on_a_plateau(double seconds, HillClimbing::TimeCaps caps, bool in_anytime = false) {
  constexpr int kChain = 6000;
  std::vector<std::pair<int, int>> edges;
  std::map<int, std::vector<std::uint32_t>> helpful;
  for (int n = 0; n + 1 < kChain; ++n) {
    helpful[n] = {static_cast<std::uint32_t>(edges.size())};
    edges.emplace_back(n, n + 1);
  }
  edges.emplace_back(0, kChain);
  std::vector<int> h(kChain + 1, 5);
  h[kChain] = 0;
  SearchLimits limits;
  limits.seconds = seconds;
  auto fallback =
      std::make_unique<BestFirstSearch>(no_task(), std::make_unique<Graph>(kChain + 1, edges, std::vector<int>{kChain}),
                                        limits, Kind::kGreedy, std::make_unique<Table>(h, false));
  auto climb = std::make_unique<HillClimbing>(no_task(), std::make_unique<Graph>(kChain + 1, edges, std::vector<int>{kChain}),
                                              limits, std::make_unique<SlowTable>(h, false, helpful), std::move(fallback));
  climb->set_time_caps(caps);
  HillClimbing* climbing = climb.get();
  if (in_anytime) {
    // Driven step by step by an anytime search (which then finds no
    // cheaper plan than the one step): the caps must count its time too.
    AnytimeSearch anytime(
        no_task(), nullptr, limits, std::move(climb), [&] { return std::make_unique<Table>(h, true); },
        [&] { return std::unique_ptr<StateSpace>(std::make_unique<Graph>(kChain + 1, edges, std::vector<int>{kChain})); });
    EXPECT_EQ(anytime.run(), SearchStatus::kSolved);
    EXPECT_EQ(anytime.plan().size(), 1U);
    return anytime.statistics().expanded;
  }
  EXPECT_EQ(climbing->run(), SearchStatus::kSolved);
  EXPECT_TRUE(climbing->fell_back());
  EXPECT_EQ(climbing->plan().size(), 1U);
  return climbing->statistics().expanded;  // the climb's, and the fallback's one
}

TEST(ToyModel, HillClimbingLeavesAWidePlateauAfterItsTimeCap) {
  // After 2,000 breadth-first expansions the phase walks the plateau
  // best-first; a 0.1 s cap ends the walk long before the chain's end.
  EXPECT_LT(climb_on_a_plateau(60, {.plateau_seconds = 0.1, .climb_share = 1}), 4500);
  // Without the cap (100 s), the walk goes to the end of the chain.
  EXPECT_GE(climb_on_a_plateau(60, {.plateau_seconds = 100, .climb_share = 1}), 5999);
}

TEST(ToyModel, HillClimbingTakesAtMostItsShareOfTheTimeLimit) {
  // A third of a 0.9 s limit: the climb falls back after 0.3 s, fewer than
  // 3,000 expansions (and a few while the clock is read less often); the
  // fallback then solves well within the limit.
  EXPECT_LT(climb_on_a_plateau(0.9, {.plateau_seconds = 100, .climb_share = 1.0 / 3}), 3300);
  // With the whole limit as its share, it walks the chain to its end first
  // (as it needs no more than 0.6 s of the 60 s).
  EXPECT_GE(climb_on_a_plateau(60, {.plateau_seconds = 100, .climb_share = 1}), 5999);
  // The same share when the climb is an anytime search's first (the anytime
  // alias's climb never fell back before: barman and visitall unsolved).
  EXPECT_LT(climb_on_a_plateau(0.9, {.plateau_seconds = 100, .climb_share = 1.0 / 3}, true), 3300);
}

TEST(ToyModel, AnytimeSearchImprovesItsFirstPlanToAShortestOne) {
  const std::vector<int> misleading = {3, 3, 1, 1, 0, 1};
  auto first = std::make_unique<BestFirstSearch>(no_task(), two_roads(), SearchLimits{}, Kind::kGreedy,
                                                 std::make_unique<Table>(misleading, false));
  std::vector<std::size_t> lengths;
  AnytimeSearch anytime(
      no_task(), nullptr, {}, std::move(first),
      [] { return std::make_unique<Table>(std::vector<int>{2, 1, 1, 1, 0, 1}, true); },
      [] { return std::unique_ptr<StateSpace>(two_roads()); });
  anytime.set_on_plan([&](const std::vector<Transition>& p, const SearchStatistics&) { lengths.push_back(p.size()); });
  ASSERT_EQ(anytime.run(), SearchStatus::kSolved);
  EXPECT_EQ(lengths, (std::vector<std::size_t>{4, 2}));
  EXPECT_EQ(two_roads()->walk(anytime.plan()), (std::vector<int>{0, 1, 4}));
}

// The state tables' chunks: kept for the thread's next table, within a cap.
TEST(ChunkCache, AFreedChunkServesTheNextTableOfTheThread) {
  std::thread([] {
    EXPECT_EQ(ChunkCache::held(), 0U);
    const std::size_t chunk = (std::size_t{1} << 10) * 3 * sizeof(std::uint64_t);
    {
      ChunkedVector<std::uint64_t, 10> v(3);
      for (int i = 0; i < 2000; ++i) v.push_back()[0] = static_cast<std::uint64_t>(i);  // two chunks
      EXPECT_EQ(v[1999][0], 1999U);
      EXPECT_EQ(v.bytes(), 2 * chunk);
    }
    EXPECT_EQ(ChunkCache::held(), 2 * chunk);  // both kept
    {
      ChunkedVector<std::uint64_t, 10> w(3);
      w.push_back()[0] = 7;
      EXPECT_EQ(ChunkCache::held(), chunk);  // one taken back
      ChunkedVector<std::uint32_t, 10> other(1);  // another size: a chunk of its own
      other.push_back()[0] = 1;
      EXPECT_EQ(ChunkCache::held(), chunk);
    }
    // Past the cap a freed chunk goes back to the C library.
    {
      ChunkedVector<std::uint64_t, 16> big(8);  // 4 MB chunks
      big.push_back()[0] = 1;
    }
    EXPECT_LE(ChunkCache::held(), ChunkCache::kCachedBytes);
  }).join();
}

// The lifted engine: the same searches on the matcher's successors.

std::string src(const std::string& p) { return std::string(ATOMPLAN_SOURCE_DIR) + "/" + p; }

std::shared_ptr<Task> blocks(const std::string& problem) {
  auto kb = std::make_shared<atomspace::AtomSpace>();
  auto top = pddl::translate(*kb, src("tests/data/benchmarks/ipc2000-blocks/domain.pddl"),
                            src("tests/data/benchmarks/ipc2000-blocks/track1/" + problem));
  EXPECT_TRUE(top.ok()) << (top.ok() ? "" : top.error().to_string());
  if (!top) return nullptr;
  auto t = make_task(std::move(kb), top.value());
  return t.ok() ? t.value() : nullptr;
}

TEST(LiftedEngine, EveryHeuristicSearchSolvesAsOnTheGroundedEngine) {
  for (const char* problem : {"probBLOCKS-4-0.pddl", "probBLOCKS-5-1.pddl", "probBLOCKS-6-2.pddl"}) {
    auto task = blocks(problem);
    ASSERT_TRUE(task);
    for (const char* search : {"astar(lmcut())", "astar(hmax())", "astar(blind())", "gbfs(hff())",
                               "gbfs(hff(), lmcount())", "gbfs(goalcount())", "ehc(hff())", "anytime(hff())"}) {
      PlanRequest request;
      request.search = search;
      request.improve = false;
      request.seconds = 20;
      request.engine = Engine::kGrounded;
      const PlanResult grounded = plan(*task, request);
      request.engine = Engine::kLifted;
      const PlanResult lifted = plan(*task, request);
      ASSERT_EQ(lifted.status, PlanStatus::kSolved) << problem << " " << search;
      ASSERT_EQ(grounded.status, PlanStatus::kSolved) << problem << " " << search;
      EXPECT_EQ(lifted.engine, Engine::kLifted);
      EXPECT_TRUE(validate_transitions(*task, lifted.plan).valid) << problem << " " << search;
      if (std::string(search).rfind("astar", 0) == 0) {  // optimal: the same length
        EXPECT_EQ(lifted.plan.size(), grounded.plan.size()) << problem << " " << search;
      }
    }
  }
}

TEST(LiftedEngine, ItsOperatorsAreTheGroundedTasks) {
  auto task = blocks("probBLOCKS-5-1.pddl");
  ASSERT_TRUE(task);
  auto g = GroundedTask::ground(*task);
  ASSERT_TRUE(g.ok());
  LiftedSuccessorGenerator gen(*task);
  auto space = std::make_unique<LiftedSpace>(*task, gen, g.value().get());
  LiftedSpace& lifted = *space;
  BestFirstSearch astar(*task, std::move(space), {}, Kind::kAStar, std::move(make_heuristic("lmcut", *g.value()).value()));
  ASSERT_EQ(astar.run(), SearchStatus::kSolved);
  EXPECT_EQ(lifted.unmatched_operators(), 0U);  // every transition the matcher found is a grounded operator
  // The states' facts are the grounded task's: the same h as on packed states.
  auto h = make_heuristic("hff", *g.value());
  const std::vector<std::uint64_t> init = g.value()->pack(task->initial);
  EXPECT_EQ(h.value()->compute(lifted.facts(0)), h.value()->compute(init.data()));
}

TEST(LiftedEngine, ADomainThatCannotBeGroundedGetsTheGoalsHeuristics) {
  auto task = load_task({src("tests/data/choice-domain.scm"), src("tests/data/lights-problem.scm")});
  ASSERT_TRUE(task.ok());
  for (const char* search : {"gbfs(goalcount())", "astar(blind())", "ehc(goalcount())", "anytime(goalcount())"}) {
    PlanRequest request;
    request.search = search;
    const PlanResult r = plan(*task.value(), request);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << search;
    EXPECT_EQ(r.engine, Engine::kLifted);
    EXPECT_TRUE(validate_transitions(*task.value(), r.plan).valid) << search;
  }
  // A* with blind is breadth-first: a shortest plan, as bfs finds.
  PlanRequest bfs, astar;
  astar.search = "astar(blind())";
  EXPECT_EQ(plan(*task.value(), astar).plan.size(), plan(*task.value(), bfs).plan.size());
  // A heuristic that needs the grounding cannot run it: the reason names those that can.
  PlanRequest hff;
  hff.search = "gbfs(hff())";
  const PlanResult refused = plan(*task.value(), hff);
  EXPECT_EQ(refused.status, PlanStatus::kUnsupported);
  ASSERT_FALSE(refused.reasons.empty());
  EXPECT_NE(refused.reasons[0].message.find("goalcount()"), std::string::npos) << refused.reasons[0].message;
}

}  // namespace
}  // namespace atomplan::planner
