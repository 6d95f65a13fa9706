// OpenCog's content order of atoms.
//
// OpenCog 2023 compares atoms by content (Handle's operator<, Atom::operator<):
// their content hashes first, a Merkle hash over the type names, the node
// names and the outgoing sets (the members of an unordered link taken in that
// same order). Sets of atoms (HandleSet, the clauses of an AndLink) and the
// members of unordered links follow it, and so do the orders atomplan must
// reproduce to answer as OpenCog does: of free variables (opencog_order.h) and
// of the clauses the search starts from (opencog_start.h).
//
// The hashes use the standard library's std::hash<std::string>, as OpenCog's
// do; OpenCog is built with libstdc++, and so is atomplan on the systems it is
// built for (GCC or Clang on Debian), which makes the orders agree.
#pragma once

#include <cstdint>

#include <absl/container/flat_hash_map.h>

#include "atomspace/atomspace.h"

namespace atomplan::query {

class OpenCogOrder {
 public:
  explicit OpenCogOrder(const atomspace::AtomView& view) : v_(view) {}

  // Node::compute_hash and Link::compute_hash.
  std::uint64_t hash(atomspace::Handle h);
  // Atom::operator<: by hash, then type, name or arity and members.
  bool less(atomspace::Handle a, atomspace::Handle b);

 private:
  const atomspace::AtomView& v_;
  absl::flat_hash_map<atomspace::Handle, std::uint64_t> hashes_;
};

}  // namespace atomplan::query
