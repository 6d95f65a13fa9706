// BestFirstSearch: A*, weighted A* and greedy best-first search, on any
// StateSpace (the grounded engine, the lifted one, a toy model).
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <queue>
#include <vector>

#include <absl/container/flat_hash_map.h>

#include "planner/grounding/grounded_task.h"
#include "planner/heuristics/heuristic.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_space.h"
#include "planner/analysis/symmetry.h"

namespace atomplan::planner {

// Best-first search with a heuristic: A* (f = g + h, g the path's cost, the
// goal tested at expansion; optimal with an admissible h: a closed state
// reached by a cheaper path is reopened, since LM-cut is not consistent) or
// greedy best-first (h alone, lazy as LAMA's: successors wait under their
// parent's h as (parent, operator) pairs and become states when taken, so
// only expanded states are stored; the goal is tested when a state is
// generated; with preferred operators, which h_FF gives, their successors
// also go to a second open list that is taken from in turn).
class BestFirstSearch : public SearchAlgorithm {
 public:
  enum class Kind { kAStar, kGreedy };
  BestFirstSearch(const Task& task, std::unique_ptr<StateSpace> space, SearchLimits limits, Kind kind,
                  std::unique_ptr<Heuristic> h);
  // On the grounded engine (a GroundedSpace of `grounded`).
  BestFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits, Kind kind,
                  std::unique_ptr<Heuristic> h, const ObjectSymmetries* symmetries = nullptr);
  // A*: f = g + weight * h (weighted A* for weight > 1).
  void set_weight(int weight) { weight_ = weight; }
  // What g counts: the operators' costs (the default), the steps (kOne), or
  // the costs plus one unit each. The heuristics count what they were made with.
  void set_cost_type(CostType type) { cost_type_ = type; }
  // Only plans that cost less than `bound` (under the cost type): costlier
  // paths are pruned.
  void set_bound(std::uint32_t bound) { bound_ = bound; }
  // Greedy search: one more heuristic, with open lists of its own that the
  // search alternates with (as LAMA alternates h_FF and landmarks).
  void add_heuristic(std::unique_ptr<Heuristic> h) { hs_.push_back(std::move(h)); }
  // Greedy search: one more open list, a type-based one (TypeList), taken
  // from in turn with the others (never boosted).
  void set_type_based(bool on) { type_based_ = on; }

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
  // A greedy search's open list: a FIFO bucket a value of h, each a deque,
  // so that no push copies the list (a vector doubling past a gigabyte
  // stalled one step for seconds, past the time limit). It takes entries in
  // the heap's order: within a bucket, by parent then operator, since the
  // parent is the state just expanded and states are numbered as they are
  // expanded. Values of h from kBuckets on go to a heap. A bucket keeps only
  // (parent, operator), 8 bytes, as Fast Downward's lazy search does: its h
  // is the bucket's, and the successor's g is the caller's to work out (from
  // the parent's); a popped entry's g is undefined.
  class GreedyList {
   public:
    static constexpr int kBuckets = 1 << 14;
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    std::size_t bytes() const;
    void push(const Entry& e);
    Entry pop();  // the least; the list must not be empty

   private:
    struct Slot {
      std::uint32_t id, op;
    };
    // A bucket: entries in blocks of kBlock, so that growing copies nothing
    // and freeing a list of gigabytes is a few thousand frees, not millions.
    class Fifo {
     public:
      static constexpr std::size_t kBlock = 4096;
      Fifo() = default;
      Fifo(const Fifo&) = delete;  // so that a vector of them moves them
      Fifo(Fifo&&) = default;
      Fifo& operator=(const Fifo&) = delete;
      Fifo& operator=(Fifo&&) = default;
      bool empty() const { return blocks_.empty(); }
      void push(const Slot& e) {
        if (blocks_.empty() || tail_ == kBlock) {
          blocks_.push_back(std::make_unique<Slot[]>(kBlock));
          tail_ = 0;
        }
        blocks_.back()[tail_++] = e;
      }
      Slot pop() {
        const Slot e = blocks_.front()[head_++];
        if (head_ == kBlock || (blocks_.size() == 1 && head_ == tail_)) {
          blocks_.pop_front();
          head_ = 0;
          if (blocks_.empty()) tail_ = 0;
        }
        return e;
      }

     private:
      std::deque<std::unique_ptr<Slot[]>> blocks_;
      std::size_t head_ = 0, tail_ = 0;  // in the first block, and in the last
    };
    std::vector<Fifo> buckets_;
    std::size_t least_ = 0;  // no bucket below holds an entry
    Queue beyond_;
    std::size_t size_ = 0;
  };
  // Type-based exploration (Xie, Müller & Holte 2014): entries by type, the
  // pair (h of the first heuristic, g); a pop takes a type uniformly at
  // random, then one of its entries at random (a fixed seed: runs repeat).
  class TypeList {
   public:
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    void push(const Entry& e);
    Entry pop();  // the list must not be empty

   private:
    absl::flat_hash_map<std::uint64_t, std::uint32_t> bucket_of_;  // type -> bucket
    std::vector<std::vector<Entry>> buckets_;
    std::vector<std::uint64_t> types_;  // per bucket
    std::size_t size_ = 0;
    std::uint64_t rng_ = 0x9e3779b97f4a7c15ULL;
    std::uint64_t next_random();
  };
  void push(Queue& q, std::uint32_t id, std::uint32_t g, int h);
  void push_successor(GreedyList& q, std::uint32_t parent, std::uint32_t op, std::uint32_t g, int h);
  SearchStatus greedy_step();

  std::unique_ptr<StateSpace> space_;
  Kind kind_;
  int weight_ = 1;
  CostType cost_type_ = CostType::kNormal;
  std::uint32_t bound_ = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::unique_ptr<Heuristic>> hs_;  // hs_[0] is the search's; greedy search may have more
  std::vector<std::uint32_t> g_of_;
  std::vector<std::uint32_t> g_expanded_;  // greedy search: g of each expanded state (by id)
  std::vector<int> h_of_;  // A*: each state's h (-1: not computed)
  std::vector<char> closed_;
  std::vector<Queue> queues_;        // A*: the open list
  std::vector<GreedyList> lists_;    // greedy, per heuristic i: 2i all successors, 2i + 1 preferred ones
  bool type_based_ = false;
  TypeList types_;                   // greedy with type_based_: taken from after lists_ in turn
  std::vector<long long> priority_;  // per queue: taken from when lowest
  std::vector<int> best_;            // per heuristic: the best h expanded
  std::vector<int> h_values_;
  std::vector<std::uint32_t> applicable_, preferred_;
  bool started_ = false;
  static constexpr long long kBoost = 1000;
};

}  // namespace atomplan::planner
