// Object symmetries: interchangeable objects, found in the task's atoms, and
// the canonical form of a state under them.
//
// Two objects are interchangeable when neither occurs in the goal or in any
// action, no fact relates either to another candidate, and their static
// facts are the same up to renaming (e.g. the empty bins of the paper's
// task). Each class of interchangeable objects acts as a full symmetric
// group. canonicalize() orders a class's members by the facts that hold of
// them, so symmetric states usually get one form; it always returns a
// symmetric image of its input, so equal forms imply symmetric states. A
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
  // Writes into `out` (words() words) the canonical form of `bits`.
  void canonicalize(const std::uint64_t* bits, std::uint64_t* out) const;

 private:
  struct Class {
    std::vector<Handle> members;
    // slot[i][j]: the fact of template j about member i, or -1.
    std::vector<std::vector<std::int32_t>> slot;
    std::vector<std::uint64_t> present;  // per member: the templates that exist for it
    std::size_t templates = 0;
  };
  std::vector<Class> classes_;
  std::size_t words_ = 1;
  mutable std::vector<std::uint64_t> sig_;  // canonicalize() work space
  mutable std::vector<std::uint32_t> order_;
};

}  // namespace atomplan::planner
