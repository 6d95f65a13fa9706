// OpenCog's canonical order of a scope's variables.
//
// Where a query declares no variables (or declares them in a VariableSet),
// OpenCog orders them by their place in the body, not by the order they are
// written in, so that alpha-equivalent queries agree: the members of an
// unordered link are sorted (by OpenCog's type number, then arity, then
// members; constant nodes by their content hashes; variables by the
// multiset of their paths to the root), and the variables taken in that
// order, each at its first occurrence. That order is the order of the values
// in each result ListLink, so atomplan reproduces it to give OpenCog's
// answers. The type order is that of the 2023 AtomSpace's atom_types.script.
#pragma once

#include <span>
#include <vector>

#include "atomspace/atomspace.h"

namespace atomplan::query {

using atomspace::AtomView;
using atomspace::Handle;

// `vars`, reordered as OpenCog orders the free variables of the scoped terms
// `terms` (the body; with a VariableSet, the body and the rewrites).
// Variables of `vars` that occur in no term keep their place at the end.
std::vector<Handle> opencog_variable_order(const AtomView& view, std::span<const Handle> terms,
                                           std::span<const Handle> vars);

}  // namespace atomplan::query
