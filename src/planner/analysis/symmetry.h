// Object symmetries: interchangeable objects, found in the task's atoms, and
// the canonical form of a state under them.
//
// Two objects are interchangeable when neither occurs in any action, the
// goal wants them alike (a goal that is a set of facts: the same facts up to
// renaming; another goal: neither occurs in it), no fact relates either to
// another candidate, and their static facts are the same up to renaming
// (e.g. the empty bins of the paper's task, gripper's balls). Where facts
// relate candidates (a sandwich on a tray), a greedy vertex cover of those
// pairs is kept fixed, so that the others stay candidates. Each class of interchangeable objects acts as a full symmetric
// group. canonicalize() writes a key: the state's facts about no class
// member, then per class the multiset of its members' signatures (which of
// the class's fact templates hold of each), sorted. Two states have the same
// key exactly when a permutation within the classes maps one onto the other. A
// breadth-first search that detects duplicates on canonical forms is still
// complete and optimal, and its plans are real paths (it stores the states
// as reached).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/task/task.h"
#include "atomplan/stop.h"

namespace atomplan::planner {

// Its const methods touch no mutable state: one object may serve searches in
// several threads.
class ObjectSymmetries {
 public:
  // With `byte_tables` (the default), canonicalize() gathers the classes'
  // facts a state byte at a time through precomputed tables; without, a bit
  // at a time (the reference the tests compare the tables with).
  // `stop` ends the detection early with no symmetries (always sound).
  static ObjectSymmetries find(const Task& task, const GroundedTask& grounded, bool byte_tables = true,
                               const StopFlag* stop = nullptr);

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
  template <std::size_t W = 0>
  void canonicalize_from(const std::uint64_t* bits, const std::uint64_t* parent_signatures, std::uint64_t* out) const {
    const std::size_t words = W != 0 ? W : words_;
    for (std::size_t w = 0; w < words; ++w) out[w] = bits[w] & outside_[w];
    const std::size_t sig_words = W != 0 ? 1 : sig_words_;
    for (std::size_t w = 0; w < sig_words; ++w) out[words + w] = parent_signatures[w];
  }
  // Whether operator `op` changes the class facts of one member of one class
  // only (as picking an object from a bin or placing it into one does), with
  // the signatures in one word: then a successor's key is its parent's with
  // one signature replaced, see canonicalize_step().
  bool steps_one(std::uint32_t op) const { return op < steps_.size() && steps_[op].k != 0; }
  // The members' signatures in the state `bits`, unsorted (one word; for
  // canonicalize_step()).
  std::uint64_t gather(const std::uint64_t* bits) const {
    std::uint64_t gathered = 0;
    const std::uint64_t* table = flat_.data();
    for (const Lookup& l : lookups_) {
      gathered |= table[(bits[l.word] >> l.shift) & 0xffU];
      table += 256;
    }
    return gathered;
  }
  // The key of `bits`, reached by such an operator from a state whose
  // signatures, unsorted, are `parent_gathered` and whose key ends in
  // `parent_signatures`: the member's old signature is taken out of the
  // sorted ones and its new one put in its place. W: words(), or 0 (known
  // when compiled or not, as in PackedStates).
  template <std::size_t W = 0>
  void canonicalize_step(const std::uint64_t* bits, std::uint64_t parent_gathered, const std::uint64_t* parent_signatures,
                         std::uint32_t op, std::uint64_t* out) const;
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
  // Per operator, see steps_one(): the class's fields (k members of t bits
  // from bit `base` of the signature word; k = 0: not such an operator), the
  // member, and the signature bits the operator clears and sets.
  struct Step {
    std::uint8_t k = 0, t = 0, base = 0, member = 0;
    std::uint64_t clear = 0, set = 0;
  };
  std::vector<Step> steps_;
  void build_steps(const GroundedTask& g);
  // Detection (symmetry.cc): a class of `members`, nullopt when no state fact
  // is about it or too many are (`stopped` when `stop` ended it); the tables
  // made once the classes are known.
  static std::optional<Class> make_class(const AtomSpace& kb, const GroundedTask& g, const std::vector<Handle>& members,
                                         const StopFlag* stop, bool& stopped);
  void finish(const GroundedTask& g, bool byte_tables);
  std::vector<std::uint64_t> outside_;      // the facts about no class member
};

template <std::size_t W>
void ObjectSymmetries::canonicalize_step(const std::uint64_t* bits, std::uint64_t parent_gathered,
                                         const std::uint64_t* parent_signatures, std::uint32_t op,
                                         std::uint64_t* out) const {
  const std::size_t words = W != 0 ? W : words_;
  for (std::size_t w = 0; w < words; ++w) out[w] = bits[w] & outside_[w];
  const Step& s = steps_[op];
  const std::size_t k = s.k, t = s.t, base = s.base;
  const std::uint64_t mask = (std::uint64_t{1} << t) - 1;  // t < 64: a class has two members or more
  const std::uint64_t old = (parent_gathered >> (base + s.member * t)) & mask;
  const std::uint64_t now = (old & ~s.clear) | s.set;
  std::uint64_t key = parent_signatures[0];
  if (now != old) {
    // The class's fields, largest first: `old` sits after the fields greater
    // than it; it is taken out (the fields above move down one), and `now`
    // goes in after the remaining fields greater than it (those above move up).
    const std::uint64_t region = k * t == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << (k * t)) - 1;
    const std::uint64_t r = (key >> base) & region;
    std::size_t above_old = 0, above_now = 0;
    std::uint64_t rest = r;
    for (std::size_t i = 0; i < k; ++i, rest >>= t) {
      const std::uint64_t v = rest & mask;
      above_old += v > old ? 1 : 0;
      above_now += v > now ? 1 : 0;
    }
    if (old > now) --above_now;  // the old one, now gone, was counted
    const std::uint64_t below_a = (std::uint64_t{1} << (above_old * t)) - 1;
    const std::uint64_t r1 = (r & below_a) | ((r >> t) & ~below_a);
    const std::uint64_t below_b = (std::uint64_t{1} << (above_now * t)) - 1;
    const std::uint64_t r2 = (r1 & below_b) | (now << (above_now * t)) | ((r1 & ~below_b) << t);
    key = (key & ~(region << base)) | ((r2 & region) << base);
  }
  out[words] = key;
}

}  // namespace atomplan::planner
