// The task module's reading of atoms (internal): numbers, fact shapes,
// declarations and binary facts, shared by loading, the task's methods and
// diagnose().
#pragma once

#include <string_view>
#include <utility>
#include <vector>

#include "atomspace/atomspace.h"

namespace atomplan::planner {

// The value of a NumberNode.
bool number_of(const atomspace::AtomSpace& kb, atomspace::Handle h, double& out);
// Does `atom` have the shape of `templ` (template variables match anything)?
bool has_shape(const atomspace::AtomView& v, atomspace::Handle templ, atomspace::Handle atom);
// The predicates named by (Evaluation (Predicate "<kind>") (Predicate P)).
std::vector<atomspace::Handle> declared(const atomspace::AtomSpace& kb, const std::vector<atomspace::Handle>& facts,
                                        std::string_view kind);
// (Evaluation (Predicate "<kind>") (List a b)) pairs.
std::vector<std::pair<atomspace::Handle, atomspace::Handle>> declared_pairs(
    const atomspace::AtomSpace& kb, const std::vector<atomspace::Handle>& atoms, std::string_view kind);
// The arguments of a binary fact of predicate `pred`: (Evaluation pred (List a b)).
bool binary_fact(const atomspace::AtomView& v, atomspace::Handle f, atomspace::Handle pred, atomspace::Handle& a,
                 atomspace::Handle& b);

}  // namespace atomplan::planner
