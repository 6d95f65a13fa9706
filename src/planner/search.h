// Search algorithms over planner states.
//
// SearchAlgorithm owns the limits (time, memory, expansions) and the
// statistics once for all; an algorithm implements step(), one expansion,
// returning a status. Two algorithms:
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
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <absl/container/flat_hash_set.h>

#include "planner/grounded.h"
#include "planner/successors.h"
#include "planner/symmetry.h"
#include "planner/task.h"
#include "util/chunked_vector.h"

namespace atomplan::planner {

enum class SearchStatus { kInProgress, kSolved, kUnsolvable, kTimeLimit, kMemoryLimit, kExpansionLimit };
std::string to_string(SearchStatus s);

struct SearchLimits {
  double seconds = 60;
  std::size_t memory_bytes = std::size_t{4} << 30;
  long long max_expansions = -1;  // negative: none
};

struct SearchStatistics {
  long long expanded = 0;
  long long generated = 0;
  long long states = 0;  // distinct states stored (BFS) / nodes stored (paper)
  double seconds = 0;
  std::size_t peak_bytes = 0;  // the search's own data structures
};

class SearchAlgorithm {
 public:
  SearchAlgorithm(const Task& task, SearchLimits limits) : task_(task), limits_(limits) {}
  virtual ~SearchAlgorithm() = default;

  SearchStatus run();
  const std::vector<Transition>& plan() const { return plan_; }
  const SearchStatistics& statistics() const { return stats_; }
  // Called about once a second during run().
  void set_progress(std::function<void(const SearchStatistics&)> f) { progress_ = std::move(f); }

 protected:
  virtual SearchStatus step() = 0;
  virtual std::size_t memory_bytes() const = 0;

  const Task& task_;
  SearchLimits limits_;
  SearchStatistics stats_;
  std::vector<Transition> plan_;

 private:
  std::function<void(const SearchStatistics&)> progress_;
};

// Stores states once, by content; ids are dense from 0.
class StateRegistry {
 public:
  StateRegistry();
  // The id of `s`, and whether it was new.
  std::pair<std::uint32_t, bool> insert(const State& s);
  State get(std::uint32_t id) const;
  std::size_t size() const { return begin_.size() - 1; }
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
  std::span<const Handle> slice(std::uint32_t id) const {
    return {data_.data() + begin_[id], data_.data() + begin_[id + 1]};
  }
  std::vector<Handle> data_;
  std::vector<std::uint32_t> begin_;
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
  std::vector<Transition> via_;
  std::size_t via_values_bytes_ = 0;
  std::size_t next_ = 0;  // the queue is the registry's id order
  bool started_ = false;
  std::vector<Transition> transitions_;
  std::vector<State> successors_;
};

// Breadth-first graph search on the grounded engine's packed states: the
// same algorithm as BreadthFirstSearch (same plans), at a fraction of the cost.
class GroundedBreadthFirstSearch : public SearchAlgorithm {
 public:
  // With `symmetries`, duplicates are detected on canonical forms (fewer
  // states, the same plan length); the states stored are those reached.
  GroundedBreadthFirstSearch(const Task& task, GroundedTask& grounded, SearchLimits limits,
                             const ObjectSymmetries* symmetries = nullptr);

 protected:
  SearchStatus step() override;
  std::size_t memory_bytes() const override;

 private:
  struct Hash {
    using is_transparent = void;
    const GroundedBreadthFirstSearch* s;
    std::size_t operator()(std::uint32_t id) const { return *s->hashes_[id]; }
    std::size_t operator()(const std::uint64_t* w) const { return s->hash_words(w); }
  };
  struct Eq {
    using is_transparent = void;
    const GroundedBreadthFirstSearch* s;
    bool operator()(std::uint32_t a, std::uint32_t b) const { return a == b; }
    bool operator()(std::uint32_t a, const std::uint64_t* w) const {
      const std::uint64_t* k = s->key(a);
      for (std::size_t i = 0; i < s->words_; ++i) {
        if (k[i] != w[i]) return false;
      }
      return true;
    }
    bool operator()(const std::uint64_t* w, std::uint32_t a) const { return (*this)(a, w); }
  };
  const std::uint64_t* bits(std::uint32_t id) const { return data_[id]; }
  // The form duplicates are detected on: the state itself, or its canonical form.
  const std::uint64_t* key(std::uint32_t id) const { return symmetries_ ? canon_[id] : bits(id); }
  std::size_t hash_words(const std::uint64_t* w) const;
  // The id of the state in `scratch_`, and whether it is new.
  std::pair<std::uint32_t, bool> insert_scratch();

  GroundedTask& g_;
  const ObjectSymmetries* symmetries_;
  std::size_t words_;
  ChunkedVector<std::uint64_t> data_;   // the states as reached, words_ words each
  ChunkedVector<std::uint64_t> canon_;  // with symmetries: the canonical form of each state
  std::vector<std::uint64_t> scratch_, canon_scratch_;
  ChunkedVector<std::uint32_t> parent_, op_;
  ChunkedVector<std::size_t> hashes_;  // per state, so that rehashing never reads the states
  std::vector<std::uint32_t> applicable_;
  absl::flat_hash_set<std::uint32_t, Hash, Eq> index_;
  std::size_t next_ = 0;
  bool started_ = false;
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
