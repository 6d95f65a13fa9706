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
  // With `byte_tables` (the default), canonicalize() gathers the classes'
  // facts a state byte at a time through precomputed tables; without, a bit
  // at a time (the reference the tests compare the tables with).
  static ObjectSymmetries find(const Task& task, const GroundedTask& grounded, bool byte_tables = true);

  bool empty() const { return classes_.empty(); }
  // The classes, as their members (for reports and tests).
  std::vector<std::vector<Handle>> classes() const;
  // The length of a key, in 64-bit words.
  std::size_t key_words() const { return key_words_; }
  // Writes into `out` (key_words() words) the key of the state `bits`.
  void canonicalize(const std::uint64_t* bits, std::uint64_t* out) const;
  // Whether operator `op` leaves every class fact as it is: then a
  // successor's key is its parent's signatures beside its own other facts.
  bool keeps_signatures(std::uint32_t op) const { return op < keeps_.size() && keeps_[op] != 0; }
  // The key of `bits`, reached by such an operator from a state whose key
  // ends in `parent_signatures` (key_words() - words() words).
  void canonicalize_from(const std::uint64_t* bits, const std::uint64_t* parent_signatures, std::uint64_t* out) const;
  // A key is the state's words masked by outside() (its facts about no class
  // member), then the classes' signatures.
  const std::uint64_t* outside() const { return outside_.data(); }

 private:
  struct Class {
    std::vector<Handle> members;
    // slot[i * templates + j]: the fact of template j about member i, or -1.
    std::vector<std::int32_t> slot;
    std::size_t templates = 0;
  };
  // A byte of the state that holds facts of a class (its word and shift):
  // entry v of its table (sig_words_ words at flat_[(i * 256 + v) * sig_words_]
  // for the i-th lookup) has the signature bits that those facts set when the
  // byte's value is v.
  struct Lookup {
    std::uint32_t word = 0, shift = 0;
  };
  void build_byte_tables();
  void gather_by_bits(const std::uint64_t* bits, std::uint64_t* sig) const;
  void gather_by_bytes(const std::uint64_t* bits, std::uint64_t* sig) const;

  std::vector<Class> classes_;
  std::size_t words_ = 1;
  std::size_t key_words_ = 1;
  std::size_t sig_words_ = 0;
  std::vector<Lookup> lookups_;  // empty: gather bit by bit
  std::vector<std::uint64_t> flat_;
  std::vector<std::uint8_t> keeps_;  // per operator, see keeps_signatures()
  std::vector<std::uint64_t> outside_;      // the facts about no class member
  mutable std::vector<std::uint64_t> sig_, members_;  // canonicalize() work space
};

}  // namespace atomplan::planner
