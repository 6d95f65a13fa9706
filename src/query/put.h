// PutLink, as OpenCog 2023 executes it (PutLink::do_reduce, then the
// Instantiator's walk over the result).
//
//   (Put [vardecl] body values): the body's variables (a LambdaLink's, the
//   declaration's, or else the body's free ones) take the values: one value,
//   a ListLink of one per variable, or a SetLink of such, which gives a
//   SetLink of the results (an argument of the wrong type is left out).
//   Values that are queries (GetLink, BindLink, PutLink) are executed first.
//   Where a value is itself a variable, the LambdaLink's variable is renamed
//   to it and stays bound: the result is again a LambdaLink (OpenCog's alpha
//   conversion). A body that is a DefinedSchemaNode is its definition; a body
//   that is a PutLink is reduced first.
//
// The result is then walked as OpenCog's instantiator walks it: a GetLink
// or BindLink in it is executed (its satisfying set takes its place) and a
// PutLink in it is reduced in turn. A PutLink in a rewrite is run the same
// way once the grounding's values are in it (executor.cc).
#pragma once

#include <absl/container/flat_hash_map.h>

#include "atomspace/atomspace.h"
#include "atomplan/result.h"

namespace atomplan::query {

// The reduced and walked result, made in the table (a member of no space,
// as OpenCog's reductions are in no AtomSpace until the caller adds them);
// undefined when a single value has the wrong type (OpenCog returns nothing).
Result<atomspace::Handle> reduce_put(atomspace::AtomSpace& space, atomspace::Handle put);

// `h` walked as OpenCog's instantiator walks a reduced PutLink: queries in it
// executed, PutLinks reduced (quoted parts are left as they are).
Result<atomspace::Handle> execute_inside(atomspace::AtomSpace& space, atomspace::Handle h);

// Adds an atom made in the table to `space` as if it were written: the
// StateLink and DefineLink rules apply (AtomSpace::add_link).
atomspace::Handle add_made(atomspace::AtomSpace& space, atomspace::Handle h);

// `term` with each variable of `values` replaced by its value, made in the
// table only.
atomspace::Handle substitute_free(atomspace::AtomSpace& space, atomspace::Handle term,
                                  const absl::flat_hash_map<atomspace::Handle, atomspace::Handle>& values);

}  // namespace atomplan::query
