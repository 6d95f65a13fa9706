// AtomSpace: a set of atoms with OpenCog's semantics, and child frames.
//
// A root AtomSpace owns an AtomTable (atom_table.h) and a membership bitset.
// A frame (AtomSpace::make_frame) is layered on a parent: it sees the parent's
// atoms, adds its own and may hide some of the parent's, without changing the
// parent. Making a frame costs O(1) whatever the parent's size; membership in
// a frame is answered by walking up the chain, so deep chains are slower.
//
// All atoms of a family share one table, so handles are comparable across a
// root and its frames. AtomView is the read-only interface the pattern matcher
// searches; the planner provides other views (e.g. a state over a base space).
//
// Semantics kept from OpenCog:
//   - atoms are unique by content; unordered links are sorted by content;
//   - a closed StateLink replaces the previous closed StateLink of its key;
//   - a DefineLink gives a name one definition; a second, different one fails;
//   - a closed DeleteLink deletes its target when added and is never stored;
//   - removing an atom that has incoming links fails unless recursive.
#pragma once

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "atomspace/atom_table.h"
#include "atomplan/handle.h"
#include "atomspace/truth_value.h"
#include "atomspace/types.h"
#include "atomspace/value.h"

namespace atomplan::atomspace {

// An operation that the knowledge base refuses (e.g. a second definition).
class AtomSpaceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomView {
 public:
  explicit AtomView(std::shared_ptr<AtomTable> table) : table_(std::move(table)) {}
  virtual ~AtomView() = default;
  AtomView(const AtomView&) = delete;
  AtomView& operator=(const AtomView&) = delete;

  const AtomTable& table() const { return *table_; }
  // Is `h` in this view? Views whose membership is one or two bitsets (a root
  // space, a planner state) answer without a virtual call.
  bool contains(Handle h) const {
    if (bits_[0] != nullptr) return test_bit(*bits_[0], h) || (bits_[1] != nullptr && test_bit(*bits_[1], h));
    return contains_slow(h);
  }
  // The table itself, to intern atoms that no space holds (e.g. the facts of
  // planner states); interning changes no space's contents.
  AtomTable& shared_table() const { return *table_; }
  std::shared_ptr<AtomTable> shared_table_ptr() const { return table_; }

  Type type(Handle h) const { return table_->type(h); }
  std::string_view name(Handle h) const { return table_->name(h); }
  std::span<const Handle> outgoing(Handle h) const { return table_->outgoing(h); }
  bool is_node(Handle h) const { return table_->is_node(h); }

  template <typename F>
  void for_each_incoming(Handle h, F&& f) const {
    table_->for_each_incoming(h, [&](Handle l) {
      if (contains(l)) f(l);
    });
  }
  template <typename F>
  void for_each_of_type(Type t, F&& f) const {
    for (Handle h : table_->of_exact_type(t)) {
      if (contains(h)) f(h);
    }
  }
  std::vector<Handle> incoming(Handle h) const;
  std::vector<Handle> incoming_by_type(Handle h, Type t) const;
  // Atoms of type `t`, or of `t` and its subtypes, in handle order.
  std::vector<Handle> of_type(Type t, bool subtypes = false) const;
  // Content lookup restricted to this view (undefined handle if absent).
  Handle find_node(Type type, std::string_view name) const;
  Handle find_link(Type type, std::vector<Handle> outgoing) const;

  // Puts `out` in canonical order if `type` is unordered.
  void canonicalize(Type type, std::span<Handle> out) const;

 protected:
  // Membership when bits_ is not set (e.g. a frame walking up its parents).
  virtual bool contains_slow(Handle h) const = 0;
  static bool test_bit(const std::vector<std::uint64_t>& bits, Handle h) {
    std::size_t w = h.id / 64;
    return w < bits.size() && ((bits[w] >> (h.id % 64)) & 1U);
  }

  std::shared_ptr<AtomTable> table_;
  const std::vector<std::uint64_t>* bits_[2] = {nullptr, nullptr};
};

class AtomSpace : public AtomView {
 public:
  AtomSpace();  // a root space with its own table
  struct FrameTag {};
  AtomSpace(FrameTag, std::shared_ptr<const AtomSpace> parent);  // use make_frame
  // A frame over `parent`; the parent must not be destroyed first (the frame
  // keeps it alive).
  static std::shared_ptr<AtomSpace> make_frame(std::shared_ptr<const AtomSpace> parent);

  bool is_frame() const { return parent_ != nullptr; }
  const AtomSpace* parent() const { return parent_.get(); }
  using AtomView::contains;

  Handle add_node(Type type, std::string_view name);
  // Adds a link over atoms of this family; makes its outgoing atoms members
  // too. Applies the StateLink, DefineLink and DeleteLink rules above; returns
  // an undefined handle for a DeleteLink that deleted at once.
  Handle add_link(Type type, std::span<const Handle> outgoing);
  Handle add_link(Type type, const std::vector<Handle>& outgoing) {
    return add_link(type, std::span<const Handle>(outgoing));
  }
  // Adds a closed DeleteLink as an atom, without deleting: for front ends
  // (PDDL) that build an action's effects, which must wait for the action.
  Handle add_pending_delete(Handle target);
  // Makes an atom of the family (e.g. one from a parent or sibling) a member.
  Handle add(Handle h);

  // Removes `h` from this space. Fails (returns false) if `h` is absent, or
  // has incoming links here and `recursive` is false.
  bool remove(Handle h, bool recursive = false);

  TruthValue tv(Handle h) const;
  void set_tv(Handle h, TruthValue tv);

  // Values kept on an atom under a key atom, as OpenCog's cog-set-value!
  // (`v` must be storable(); a kNone value removes the key). Removing the
  // atom removes its values.
  void set_value(Handle h, Handle key, Value v);
  // The value at `key`, or kNone.
  Value value(Handle h, Handle key) const;
  // The keys of the atom's values, in the order they were first set.
  std::vector<Handle> keys(Handle h) const;

  // The number of atoms this space sees.
  std::size_t size() const;
  // Every atom this space sees, in handle (creation) order.
  std::vector<Handle> atoms() const;

  // The definition of a DefinedSchemaNode / DefinedPredicateNode (or any
  // node named by a DefineLink); undefined if none.
  Handle definition(Handle name) const;
  // True when `body`, or a definition of a name it holds, holds `name`
  // (a DefineLink of `name` to `body` would be a cycle).
  bool refers_to(Handle body, Handle name) const;

 protected:
  bool contains_slow(Handle h) const override;

 private:
  void insert_member(Handle h);
  void erase_member(Handle h);
  void apply_unique_link_rules(Type type, Handle h);

  std::shared_ptr<const AtomSpace> parent_;
  // Root only.
  std::vector<std::uint64_t> member_bits_;
  std::size_t member_count_ = 0;
  // Frames only.
  absl::flat_hash_set<Handle> added_;
  absl::flat_hash_set<Handle> hidden_;
  absl::flat_hash_map<Handle, TruthValue> tvs_;
  // This space's own values (a frame's shadow its parent's).
  absl::flat_hash_map<Handle, std::vector<std::pair<Handle, Value>>> values_;
};

// A space seen with some atoms more, which the space may no longer hold (what
// OpenCog's search still holds of atoms a rewrite deletes while it explores:
// the atom it started from, the clause groundings it remembers).
class HeldAtomView : public AtomView {
 public:
  HeldAtomView(const AtomSpace& space, Handle held, const absl::flat_hash_set<Handle>* also = nullptr)
      : AtomView(space.shared_table_ptr()), space_(space), held_(held), also_(also) {}
  const AtomSpace& space() const { return space_; }

 protected:
  bool contains_slow(Handle h) const override {
    return h == held_ || space_.contains(h) || (also_ != nullptr && also_->contains(h));
  }

 private:
  const AtomSpace& space_;
  Handle held_;
  const absl::flat_hash_set<Handle>* also_;
};

}  // namespace atomplan::atomspace
