// Search algorithms over planner states.
//
// SearchAlgorithm owns the limits (time, memory, expansions) and the
// statistics once for all; an algorithm implements step(), one expansion,
// returning a status. The algorithms (the registry, search_factory.h, builds
// them by name):
//   - BreadthFirstSearch: graph search with duplicate detection over
//     canonical states (sorted fluent lists); complete, and optimal in the
//     number of actions. The goal test is done when a state is generated.
//   - PaperSearch: the algorithm of Thiella et al. (AIRO 2021, section 3) as
//     written: a breadth-first *tree* search whose nodes are child AtomSpaces
//     of their parents; each action is executed "without parameters" in a
//     temporary child space to find its objects, then applied object by
//     object "with parameters" in a new child; actions follow the domain's
//     `follows` alternation; a node that repeats a state of its own branch
//     is dropped. It exists to reproduce the paper and to measure the gain.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <memory>
#include <string>
#include <vector>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "planner/goal_agenda.h"
#include "planner/search_types.h"
#include "planner/grounded.h"
#include "planner/perimeter.h"
#include "planner/heuristics.h"
#include "planner/successors.h"
#include "planner/symmetry.h"
#include "planner/task.h"
#include "util/chunked_vector.h"
#include "util/stop.h"

namespace atomplan::planner {

class SearchAlgorithm {
 public:
  SearchAlgorithm(const Task& task, SearchLimits limits) : task_(task), limits_(limits) {}
  virtual ~SearchAlgorithm() = default;

  SearchStatus run();
  // One step without the limits (for searches made of other searches).
  SearchStatus advance() { return step(); }
  std::size_t memory() const { return memory_bytes(); }
  const std::vector<Transition>& plan() const { return plan_; }
  const SearchStatistics& statistics() const { return stats_; }
  // Called about once a second during run().
  void set_progress(std::function<void(const SearchStatistics&)> f) { progress_ = std::move(f); }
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
};

// Stores states once, by content; ids are dense from 0. The states' facts
// live in chunks that never move, so the store grows smoothly (no doubling
// that would hold the old copy and the new one at once, past a memory limit
// checked between steps).
class StateRegistry {
 public:
  StateRegistry();
  // The id of `s`, and whether it was new.
  std::pair<std::uint32_t, bool> insert(const State& s);
  State get(std::uint32_t id) const;
  std::size_t size() const { return where_.size(); }
  std::size_t bytes() const;

 private:
  struct Hash {
    using is_transparent = void;
    const StateRegistry* r;
    std::size_t operator()(std::uint32_t id) const;
    std::size_t operator()(std::span<const Handle> s) const;
  };
  struct Eq {
    using is_transparent = void;
    const StateRegistry* r;
    bool operator()(std::uint32_t a, std::uint32_t b) const { return a == b; }
    bool operator()(std::uint32_t a, std::span<const Handle> s) const;
    bool operator()(std::span<const Handle> s, std::uint32_t a) const { return (*this)(a, s); }
  };
  static constexpr std::size_t kChunk = std::size_t{1} << 18;  // handles (1 MB)
  struct Where {
    std::uint32_t chunk, offset, length;
  };
  std::span<const Handle> slice(std::uint32_t id) const {
    const Where& w = where_[id];
    return {chunks_[w.chunk].get() + w.offset, w.length};
  }
  std::vector<std::unique_ptr<Handle[]>> chunks_;
  std::vector<std::size_t> chunk_sizes_;
  std::size_t used_ = 0;  // handles used in the last chunk
  std::vector<Where> where_;
  absl::flat_hash_set<std::uint32_t, Hash, Eq> index_;
};

class BreadthFirstSearch : public SearchAlgorithm {
 public:
  BreadthFirstSearch(const Task& task, SuccessorGenerator& gen, SearchLimits limits);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  void extract_plan(std::uint32_t goal);
  SuccessorGenerator& gen_;
  StateRegistry registry_;
  std::vector<std::uint32_t> parent_;
  std::deque<Transition> via_;  // grows in blocks, never copied whole (see StateRegistry)
  std::size_t via_values_bytes_ = 0;
  // The layer being expanded (one depth's ids, see order_layer in
  // search.cc) and where the next one starts.
  std::vector<std::uint32_t> layer_;
  std::size_t layer_pos_ = 0, next_layer_ = 0;
  bool started_ = false;
  std::vector<Transition> transitions_;
  std::vector<State> successors_;
};

// The grounded searches' store of packed states: each state once (by its
// canonical form when symmetries are given), with the parent and operator
// that first reached it, in chunked storage that never moves.
//
// Duplicates are found through an open-addressing table of its own: a slot
// is 8 bytes, the upper 32 bits of the state's hash beside its id, probed
// linearly; a key is read only when those 32 bits agree, and growing rehashes
// from the slots alone, never touching the states.
class PackedStates {
 public:
  PackedStates(std::size_t words, const ObjectSymmetries* symmetries);
  std::size_t words() const { return words_; }
  std::size_t size() const { return size_; }
  const std::uint64_t* bits(std::uint32_t id) const { return data_[id]; }
  std::uint32_t parent(std::uint32_t id) const { return links_[id][0]; }
  std::uint32_t op(std::uint32_t id) const { return links_[id][1]; }
  void set_parent(std::uint32_t id, std::uint32_t parent, std::uint32_t op) {
    links_[id][0] = parent;
    links_[id][1] = op;
  }
  // Where a successor is written before insert().
  std::uint64_t* scratch() { return scratch_.data(); }
  // The id of the state in scratch(), and whether it is new (a new state
  // gets `parent` and `op`).
  std::pair<std::uint32_t, bool> insert(std::uint32_t parent, std::uint32_t op);
  // The same for a batch (a state's successors): begin_batch(n), write
  // successor k at batch(k), stage(k, ...) each (its key is hashed and its
  // slot fetched into the cache, so that the misses overlap), then
  // insert_staged(k, ...) in order: the same ids as insert() one by one.
  void begin_batch(std::size_t n);
  std::uint64_t* batch(std::size_t k) { return batch_bits_.data() + k * words_; }
  void stage(std::size_t k, std::uint32_t parent, std::uint32_t op);
  // Optional, between stage() and insert_staged(): fetches the state the
  // first slot that agrees with successor k names.
  void fetch_staged(std::size_t k) const;
  // Whether the table has outgrown the caches (256 K slots, 2 MB), so that
  // fetch_staged() pays.
  bool large() const { return log_capacity_ > 18; }
  std::pair<std::uint32_t, bool> insert_staged(std::size_t k, std::uint32_t parent, std::uint32_t op);
  // The same for states of W words (W = words()) and keys of S more words
  // (S = 0 without symmetries, else key_words() - words()), known when
  // compiled: the loops over words unroll. W = 0: any size.
  template <std::size_t W, std::size_t S>
  void stage_fixed(std::size_t k, std::uint32_t parent, std::uint32_t op);
  template <std::size_t W, std::size_t S>
  std::pair<std::uint32_t, bool> insert_staged_fixed(std::size_t k, std::uint32_t parent, std::uint32_t op);
  // The signature words of the keys (0 without symmetries).
  std::size_t signature_words() const { return symmetries_ ? sig_words_ : 0; }
  // The transitions from state 0 to `id`.
  std::vector<Transition> path(std::uint32_t id, const GroundedTask& g) const;
  std::size_t bytes() const;

 private:
  // With symmetries a key is the state's facts outside the classes (read
  // from data_ through the mask) and its signatures (kept in sigs_).
  // (All with W and S as in stage_fixed().)
  template <std::size_t W, std::size_t S>
  bool same_key(std::uint32_t id, const std::uint64_t* key) const;
  // The key of `bits` (written to `key_out` with symmetries, else `bits`
  // itself) and the upper 32 bits of its hash.
  template <std::size_t W, std::size_t S>
  const std::uint64_t* make_key(const std::uint64_t* bits, std::uint32_t parent, std::uint32_t op,
                                std::uint64_t* key_out, std::uint64_t& tag) const;
  template <std::size_t W, std::size_t S>
  std::pair<std::uint32_t, bool> place(const std::uint64_t* bits, const std::uint64_t* key, std::uint64_t tag,
                                       std::uint32_t parent, std::uint32_t op);
  template <std::size_t W, std::size_t S>
  std::uint64_t hash_words(const std::uint64_t* w) const;
  void grow();

  std::size_t words_;
  const ObjectSymmetries* symmetries_;
  std::size_t key_words_;  // words_, or the symmetries' key length
  std::size_t sig_words_;  // key_words_ - words_
  const std::uint64_t* outside_ = nullptr;  // with symmetries: the mask of the facts outside the classes
  std::size_t size_ = 0;
  ChunkedVector<std::uint64_t> data_;  // the states as reached, words_ words each
  ChunkedVector<std::uint64_t> sigs_;  // with symmetries: each state's signatures
  ChunkedVector<std::uint32_t> links_;  // parent, operator
  std::vector<std::uint64_t> scratch_, key_scratch_;
  std::vector<std::uint64_t> batch_bits_, batch_keys_, batch_tags_;
  std::vector<std::uint64_t> slots_;  // 0 = empty, else hash32 << 32 | (id + 1)
  // The unsorted signatures of the state last expanded (see make_key).
  mutable std::uint32_t gathered_of_ = ~std::uint32_t{0};
  mutable std::uint64_t gathered_ = 0;
  unsigned log_capacity_ = 0;
};

// Breadth-first graph search on the grounded engine's packed states: the
// same algorithm as BreadthFirstSearch (same plans), at a fraction of the cost.
class GroundedBreadthFirstSearch : public SearchAlgorithm {
 public:
  // With `symmetries`, duplicates are detected on canonical forms (fewer
  // states, the same plan length); the states stored are those reached.
  // With a goal without variables, the goal is regressed into a perimeter
  // of partial states (see perimeter.h) that new states are tested against:
  // `perimeter` levels deep, grown at the start (0: the goal alone, plain
  // breadth-first search), or, with kAutoPerimeter, grown a level whenever
  // its deepest level is smaller than the layer of states about to be
  // expanded (bidirectional breadth-first search). The same plan length.
  static constexpr int kAutoPerimeter = planner::kAutoPerimeter;
  static constexpr int kDefaultPerimeter = kAutoPerimeter;
  // The most partial states a level may hold, grown at the start or as
  // needed. Grown as needed, the perimeter deepens while its deepest level
  // is at most 1/kAutoRatio of the layer (regressing a partial state costs
  // about as much as expanding 10-20 states: blocks 6-0 to 11-0 and the
  // paper task were fastest with 8-16).
  static constexpr std::size_t kMaxFixedLevel = 4096, kMaxAutoLevel = std::size_t{1} << 19, kAutoRatio = 16;
  GroundedBreadthFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                             const ObjectSymmetries* symmetries = nullptr, int perimeter = 0);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override { return states_.bytes() + perimeter_.bytes(); }

 private:
  // One expansion, for states of W words and keys of S more (see
  // PackedStates::stage_fixed); step() picks the instance once.
  template <std::size_t W, std::size_t S>
  SearchStatus expand();
  SearchStatus (GroundedBreadthFirstSearch::*expand_)() = nullptr;

  // A new state `id` that is the goal or meets the perimeter's deepest
  // level: the plan through it.
  bool reached_goal(std::uint32_t id);
  // Before the layer of states [from, to) is expanded: grows the perimeter
  // as the setting asks, testing the layer against each new level; true when
  // one of them meets it (the plan is set).
  bool grow_perimeter(std::size_t from, std::size_t to);
  void plan_through(std::uint32_t id, std::uint32_t member);

  GroundedTask& g_;
  PackedStates states_;
  int perimeter_depth_;
  GoalPerimeter perimeter_;
  std::vector<std::uint32_t> applicable_;
  // The layer being expanded (the ids of one depth, most goal facts first)
  // and where the next one starts.
  std::vector<std::uint32_t> layer_;
  std::size_t layer_pos_ = 0, next_layer_ = 0;
  std::vector<std::uint64_t> goal_mask_;
  bool started_ = false;
};

// Best-first search on packed states with a heuristic: A* (f = g + h, the
// goal tested at expansion; optimal with an admissible h: a closed state
// reached by a shorter path is reopened, since LM-cut is not consistent) or
// greedy best-first (h alone, lazy as LAMA's: successors wait under their
// parent's h as (parent, operator) pairs and become states when taken, so
// only expanded states are stored; the goal is tested when a state is
// generated; with preferred operators, which h_FF gives, their successors
// also go to a second open list that is taken from in turn).
class GroundedBestFirstSearch : public SearchAlgorithm {
 public:
  enum class Kind { kAStar, kGreedy };
  GroundedBestFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits, Kind kind,
                          std::unique_ptr<Heuristic> h, const ObjectSymmetries* symmetries = nullptr);
  // A*: f = g + weight * h (weighted A* for weight > 1).
  void set_weight(int weight) { weight_ = weight; }
  // Only plans shorter than `bound` steps: longer paths are pruned.
  void set_bound(std::uint32_t bound) { bound_ = bound; }
  // Search from this packed state instead of the initial one.
  void set_start(std::vector<std::uint64_t> start) { start_ = std::move(start); }
  // Greedy search: one more heuristic, with open lists of its own that the
  // search alternates with (as LAMA alternates h_FF and landmarks).
  void add_heuristic(std::unique_ptr<Heuristic> h) { hs_.push_back(std::move(h)); }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  // A*: a state (id) and its g and h. Greedy search: a successor not yet
  // made, the operator op applied to the state id, under id's h.
  struct Entry {
    int key, h;
    std::uint32_t g, id, op = 0;
    bool operator>(const Entry& o) const {
      if (key != o.key) return key > o.key;
      if (h != o.h) return h > o.h;
      if (id != o.id) return id > o.id;
      return op > o.op;
    }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  void push(Queue& q, std::uint32_t id, std::uint32_t g, int h);
  void push_successor(Queue& q, std::uint32_t parent, std::uint32_t op, std::uint32_t g, int h);
  SearchStatus greedy_step();

  GroundedTask& gt_;
  Kind kind_;
  int weight_ = 1;
  std::uint32_t bound_ = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint64_t> start_;
  std::vector<std::unique_ptr<Heuristic>> hs_;  // hs_[0] is the search's; greedy search may have more
  PackedStates states_;
  std::vector<std::uint32_t> g_of_;
  std::vector<int> h_of_;  // A*: each state's h (-1: not computed)
  std::vector<char> closed_;
  std::vector<Queue> queues_;        // per heuristic i: 2i all successors, 2i + 1 preferred ones
  std::vector<long long> priority_;  // per queue: taken from when lowest
  std::vector<int> best_;            // per heuristic: the best h expanded
  std::vector<int> h_values_;
  std::vector<std::uint32_t> applicable_, preferred_;
  bool started_ = false;
  static constexpr long long kBoost = 1000;
};

// Enforced hill-climbing (Hoffmann & Nebel's FF): from the current state, a
// breadth-first search over the heuristic's preferred ("helpful") operators
// until a state with a lower h appears, which becomes the current state;
// its path joins the plan. A phase that runs dry retries with every
// operator. When that fails too, or a phase exceeds its budget of
// expansions (a wide plateau), the given complete search (a greedy
// best-first search) takes over from the initial state: complete, fast where
// h_FF guides well, and with short plans.
class GroundedHillClimbing : public SearchAlgorithm {
 public:
  GroundedHillClimbing(const Task& task, GroundedTask& grounded, SearchLimits limits, std::unique_ptr<Heuristic> h,
                       std::unique_ptr<SearchAlgorithm> fallback, const ObjectSymmetries* symmetries = nullptr);
  bool fell_back() const { return falling_back_; }
  // Climb towards the first entry of a goal agenda (goal_agenda.h), then
  // the first two, and so on; ignored if the heuristic cannot take goals.
  void set_agenda(std::vector<std::vector<std::uint32_t>> agenda);
  // The same, where an entry also names landmarks: the climb aims at them
  // with the entry's goals, and a state that reaches one of them is a step
  // forward (the landmark is then dropped from the aim).
  void set_agenda(Agenda agenda);
  std::size_t agenda_entries() const { return agenda_.size(); }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  void start_phase(const std::uint64_t* root);
  // Whether `bits` is at the current goal: the agenda's prefix (its entry's
  // landmarks all reached), or the task's goal.
  bool at_current_goal(const std::uint64_t* bits);
  // The facts of the states on a path just added to the plan (and of `bits`).
  void note_reached(std::uint32_t sid);
  // Whether `bits` reaches a landmark of the entry not reached yet.
  bool reaches_pending(const std::uint64_t* bits) const;
  // The heuristic's goal: the entries' goals and the landmarks still pending.
  void aim();
  // Moves on through the agenda while `bits` is at its current goal; true
  // when `bits` is at the task's goal.
  bool advance_agenda(const std::uint64_t* bits);

  GroundedTask& gt_;
  std::unique_ptr<Heuristic> h_;
  const ObjectSymmetries* symmetries_;
  std::unique_ptr<PackedStates> phase_;              // this phase's states, from its root
  std::vector<std::vector<std::uint32_t>> helpful_;  // per phase state
  std::vector<int> phase_h_;                         // per phase state: its h
  // A plateau wider than the budget: the phase goes on best-first (lowest h,
  // then first reached) until a better state turns up, for at most two
  // thirds of the time limit (or kPlateauBudget expansions), before the
  // fallback.
  std::priority_queue<std::pair<int, std::uint32_t>, std::vector<std::pair<int, std::uint32_t>>, std::greater<>>
      plateau_;
  bool on_plateau_ = false;
  std::size_t plateau_expanded_ = 0;
  double plateau_started_ = 0;  // seconds
  std::size_t next_ = 0;
  int best_h_ = 0;
  bool all_operators_ = false;  // the retry of a phase that ran dry
  bool started_ = false;
  std::vector<std::uint32_t> applicable_;
  std::unique_ptr<SearchAlgorithm> fallback_;
  bool falling_back_ = false;
  SearchStatistics before_fallback_;
  std::vector<std::vector<std::uint32_t>> agenda_, agenda_landmarks_;
  std::size_t entry_ = 0;              // the agenda's current entry
  std::vector<std::uint32_t> subgoal_;  // the goals of entries 0..entry_
  std::vector<std::uint32_t> pending_;  // the entry's landmarks not reached yet
  std::vector<std::uint64_t> reached_;  // the facts true somewhere on the plan so far
  static constexpr std::size_t kPhaseBudget = 2000;     // expansions, breadth-first
  static constexpr std::size_t kPlateauBudget = 1000000;  // then best-first
};

// An anytime search, as LAMA: a first plan from `first`, then weighted A*
// searches (weights 5, 3, 2, 1 by default) that look only for shorter plans,
// until the last one ends or a limit is reached; the best plan is kept and
// reported through on_plan as it improves.
class AnytimeSearch : public SearchAlgorithm {
 public:
  using HeuristicMaker = std::function<std::unique_ptr<Heuristic>()>;
  AnytimeSearch(const Task& task, GroundedTask& grounded, SearchLimits limits, std::unique_ptr<SearchAlgorithm> first,
                HeuristicMaker make_h, const ObjectSymmetries* symmetries, std::vector<int> weights = {5, 3, 2, 1});
  void set_on_plan(std::function<void(const std::vector<Transition>&, const SearchStatistics&)> f) {
    on_plan_ = std::move(f);
  }
  int improvements() const { return improvements_; }

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override { return current_ ? current_->memory() : 0; }
  SearchStatus at_limit(SearchStatus limit) override { return plan_.empty() ? limit : SearchStatus::kSolved; }

 private:
  GroundedTask& gt_;
  std::unique_ptr<SearchAlgorithm> current_;
  HeuristicMaker make_h_;
  const ObjectSymmetries* symmetries_;
  std::vector<int> weights_;
  std::size_t next_weight_ = 0;
  SearchStatistics done_;  // of the searches that ended
  int improvements_ = 0;
  std::function<void(const std::vector<Transition>&, const SearchStatistics&)> on_plan_;
};

class PaperSearch : public SearchAlgorithm {
 public:
  PaperSearch(const Task& task, LiftedSuccessorGenerator& gen, SearchLimits limits);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  struct Node {
    std::int32_t parent;
    std::int32_t action;
    std::uint32_t values_begin;
    std::uint32_t fluents_begin, fluents_end;
  };
  std::shared_ptr<AtomSpace> frame_of(std::size_t node);
  void apply_with_parameters(AtomSpace& frame, const Action& a, const std::vector<Handle>& values);
  bool repeats_branch(const State& s, std::int32_t parent) const;

  LiftedSuccessorGenerator& lifted_;
  std::shared_ptr<AtomSpace> base_;  // the knowledge base with only its facts visible
  std::vector<Node> nodes_;
  std::vector<Handle> values_;
  std::vector<Handle> fluents_;
  std::size_t next_ = 0;
};

}  // namespace atomplan::planner
