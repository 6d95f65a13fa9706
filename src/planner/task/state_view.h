// StateView: what the matcher sees of one planner state.
//
// A state holds only fluents (facts some action can change); everything else
// is shared: the static facts and the structure inside facts (e.g. the
// ListLink of an on-fact) are visible in every state, and the actions' and
// goal's own atoms in none -- so a query never matches its own body here.
// Loading a state sets one bit per fluent (O(|state|)); contains() is then a
// pair of bit tests.
#pragma once

#include <cstdint>
#include <vector>

#include "atomspace/atomspace.h"
#include "planner/task/task.h"

namespace atomplan::planner {

class StateView : public atomspace::AtomView {
 public:
  explicit StateView(const Task& task);

  using AtomView::contains;  // two bit tests, set up in the constructor
  // Shows `s` (and hides the previously loaded state).
  void load(const State& s);
  // Makes the proper sub-atoms of a fluent visible as structure.
  void add_structure(Handle fluent);

 protected:
  bool contains_slow(Handle h) const override { return test(shared_, h) || test(state_, h); }

 private:
  static bool test(const std::vector<std::uint64_t>& bits, Handle h) {
    std::size_t w = h.id / 64;
    return w < bits.size() && ((bits[w] >> (h.id % 64)) & 1U);
  }
  static void set(std::vector<std::uint64_t>& bits, Handle h) {
    std::size_t w = h.id / 64;
    if (w >= bits.size()) bits.resize(std::max(w + 1, bits.size() * 2), 0);
    bits[w] |= std::uint64_t{1} << (h.id % 64);
  }
  void add_closure(Handle h);

  const Task& task_;
  std::vector<std::uint64_t> shared_;
  std::vector<std::uint64_t> state_;
  State loaded_;
};

}  // namespace atomplan::planner
