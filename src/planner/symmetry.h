// Object symmetries: interchangeable objects, found in the task's atoms, and
// the canonical form of a state under them.
//
// Two objects are interchangeable when neither occurs in the goal or in any
// action, no fact relates either to another candidate, and their static
// facts are the same up to renaming (e.g. the empty bins of the paper's
// task). Each class of interchangeable objects acts as a full symmetric
// group. canonicalize() writes a key: the state's facts about no class
// member, then per class the multiset of its members' signatures (which of
// the class's fact templates hold of each), sorted. Two states have the same
// key exactly when a permutation within the classes maps one onto the other. A
// breadth-first search that detects duplicates on canonical forms is still
// complete and optimal, and its plans are real paths (it stores the states
// as reached).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/grounded.h"
#include "planner/task.h"

namespace atomplan::planner {

class ObjectSymmetries {
 public:
  static ObjectSymmetries find(const Task& task, const GroundedTask& grounded);

  bool empty() const { return classes_.empty(); }
  // The classes, as their members (for reports and tests).
  std::vector<std::vector<Handle>> classes() const;
  // The length of a key, in 64-bit words.
  std::size_t key_words() const { return key_words_; }
  // Writes into `out` (key_words() words) the key of the state `bits`.
  void canonicalize(const std::uint64_t* bits, std::uint64_t* out) const;

 private:
  struct Class {
    std::vector<Handle> members;
    // slot[i * templates + j]: the fact of template j about member i, or -1.
    std::vector<std::int32_t> slot;
    std::size_t templates = 0;
  };
  std::vector<Class> classes_;
  std::size_t words_ = 1;
  std::size_t key_words_ = 1;
  std::vector<std::uint64_t> outside_;      // the facts about no class member
  mutable std::vector<std::uint64_t> sig_;  // canonicalize() work space
};

}  // namespace atomplan::planner
