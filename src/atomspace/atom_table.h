// AtomTable: the content-addressed store of atoms behind a family of spaces.
//
// Every atom that any AtomSpace of a family ever held is interned here exactly
// once; its Handle is its index. The table only grows: removing an atom from a
// space clears the space's membership, not the table entry, so handles stay
// valid for the frames that still see the atom. Which atoms a space holds is
// the AtomSpace's business (atomspace.h); the table knows content, the type
// index and incoming sets over all atoms it has interned.
//
// Cost model: lookup by content is one hash probe; outgoing() and name() are
// O(1) views; incoming sets are chains threaded through the outgoing slots, so
// an atom costs about 24 bytes plus 12 per outgoing slot and its name's bytes
// (and the hash index's share, about 6 bytes; the type index, 4 more, once
// something scans by type).
//
// Threads: const methods may run at once in any number of threads (the type
// index is built once, under a lock); interning may not run beside anything
// else. A caller that interns while others may read -- a planning call, which
// interns the facts of the states it makes -- holds calls() for as long as it
// works on the table (planner::plan does).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <absl/container/flat_hash_set.h>

#include "atomplan/handle.h"
#include "atomspace/types.h"

namespace atomplan::atomspace {

class AtomTable {
 public:
  AtomTable();
  AtomTable(const AtomTable&) = delete;
  AtomTable& operator=(const AtomTable&) = delete;

  // Interning. `outgoing` must already be in canonical order (AtomSpace sorts
  // unordered links before calling). Returns the existing handle if present.
  Handle intern_node(Type type, std::string_view name);
  Handle intern_link(Type type, std::span<const Handle> outgoing);
  Handle find_node(Type type, std::string_view name) const;
  Handle find_link(Type type, std::span<const Handle> outgoing) const;

  std::size_t size() const { return records_.size(); }
  Type type(Handle h) const { return records_[h.id].type; }
  bool is_node(Handle h) const { return records_[h.id].is_node; }
  // True when a VariableNode or GlobNode occurs anywhere inside the atom.
  bool has_variables(Handle h) const { return records_[h.id].has_vars; }
  std::string_view name(Handle h) const {
    const Record& r = records_[h.id];
    return r.is_node ? std::string_view(arena_).substr(r.begin, r.count) : std::string_view{};
  }
  // Valid until the next atom is interned (the storage may move then): copy
  // the members before interning while walking them.
  std::span<const Handle> outgoing(Handle h) const {
    const Record& r = records_[h.id];
    return r.is_node ? std::span<const Handle>{} : std::span<const Handle>(out_.data() + r.begin, r.count);
  }
  std::size_t arity(Handle h) const { return records_[h.id].is_node ? 0 : records_[h.id].count; }

  // Every interned link that has `h` in its outgoing set, each once, newest
  // first. Includes links that no space holds any more: callers filter.
  template <typename F>
  void for_each_incoming(Handle h, F&& f) const {
    for (std::uint32_t s = in_head_[h.id]; s != kNoSlot; s = slot_next_[s]) f(Handle(slot_owner_[s]));
  }
  std::size_t incoming_count(Handle h) const { return in_count_[h.id]; }
  // Built on first use (most uses of a table never scan by type).
  const std::vector<Handle>& of_exact_type(Type t) const {
    if (!by_type_built_.load(std::memory_order_acquire)) build_type_index();
    return by_type_[t];
  }

  // The lock of the calls that intern while others may use the table
  // (recursive: such a call may make another, as plan() replays its plan).
  std::recursive_timed_mutex& calls() const { return calls_; }

  // Total order on content, independent of insertion order: by content hash
  // (as OpenCog orders unordered links), then by type, name and outgoing
  // sets. Used to put unordered links in canonical order.
  int compare(Handle a, Handle b) const;
  // A hash of the atom's content (type, name or members' content), not of
  // its handle: equal for equal atoms in any table.
  std::uint64_t content_hash(Handle h) const { return chash_[h.id]; }

  std::size_t bytes_used() const;

 private:
  static constexpr std::uint32_t kNoSlot = 0xffffffffU;
  struct Record {
    Type type;
    bool is_node;
    bool has_vars;
    std::uint32_t begin;  // name offset in arena_, or first slot in out_
    std::uint32_t count;  // name length, or arity
  };
  struct NodeKey {
    Type type;
    std::string_view name;
  };
  struct LinkKey {
    Type type;
    std::span<const Handle> out;
  };
  std::uint64_t hash_of(const NodeKey& k) const;
  std::uint64_t hash_of(const LinkKey& k) const;

  struct Hash {
    using is_transparent = void;
    const AtomTable* t;
    std::size_t operator()(std::uint32_t id) const { return t->chash_[id]; }
    std::size_t operator()(const NodeKey& k) const { return t->hash_of(k); }
    std::size_t operator()(const LinkKey& k) const { return t->hash_of(k); }
  };
  struct Eq {
    using is_transparent = void;
    const AtomTable* t;
    bool operator()(std::uint32_t a, std::uint32_t b) const { return a == b; }
    bool operator()(std::uint32_t a, const NodeKey& k) const;
    bool operator()(const NodeKey& k, std::uint32_t a) const { return (*this)(a, k); }
    bool operator()(std::uint32_t a, const LinkKey& k) const;
    bool operator()(const LinkKey& k, std::uint32_t a) const { return (*this)(a, k); }
  };

  Handle append(Record r, std::uint64_t hash);
  void build_type_index() const;

  std::vector<Record> records_;
  std::string arena_;
  std::vector<Handle> out_;
  std::vector<std::uint32_t> slot_owner_;
  std::vector<std::uint32_t> slot_next_;
  std::vector<std::uint32_t> in_head_;
  std::vector<std::uint32_t> in_count_;
  std::vector<std::uint64_t> chash_;
  mutable std::vector<std::vector<Handle>> by_type_;
  mutable std::atomic<bool> by_type_built_ = false;
  mutable std::mutex by_type_lock_;
  mutable std::recursive_timed_mutex calls_;
  absl::flat_hash_set<std::uint32_t, Hash, Eq> index_;
};

}  // namespace atomplan::atomspace
