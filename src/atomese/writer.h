// The Atomese writer: OpenCog's indented s-expression format.
//
//   (EvaluationLink
//     (PredicateNode "on")
//     (ListLink
//       (ConceptNode "SnapRing1")
//       (ConceptNode "SnapRing2")))
//
// Truth values other than the default are written after the type name, as
// `(ConceptNode "x" (stv 0.5 0.9))`. Reading what was written gives the same
// atoms and truth values.
#pragma once

#include <string>

#include "atomspace/atomspace.h"
#include "atomspace/value.h"

namespace atomplan::atomese {

// `tvs` may be null (no truth values written).
std::string write_atom(const atomspace::AtomView& view, atomspace::Handle h, const atomspace::AtomSpace* tvs = nullptr,
                       int indent = 0);
std::string write_value(const atomspace::AtomView& view, const atomspace::Value& v,
                        const atomspace::AtomSpace* tvs = nullptr);
// One line, no indentation: `(EvaluationLink (PredicateNode "on") (ListLink ...))`.
std::string write_compact(const atomspace::AtomView& view, atomspace::Handle h);
// Every atom of the space that is not inside another one, in creation order.
std::string write_space(const atomspace::AtomSpace& space);
std::string quote_string(std::string_view s);
std::string format_number(double d);

}  // namespace atomplan::atomese
