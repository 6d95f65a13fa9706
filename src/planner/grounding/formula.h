// Formulas (PDDL's and, or, not, imply, forall, exists, read into Atomese
// connectives) ground into disjunctive normal form over fact atoms, so that
// an operator's or a goal's condition becomes facts that must hold and must
// not, one such pair per alternative (the grounding's normalisation).
#pragma once

#include <cstddef>
#include <vector>

#include <absl/container/flat_hash_set.h>

#include "atomplan/result.h"
#include "planner/task/task.h"
#include "query/pattern.h"

namespace atomplan::planner {

// An alternative: atoms that must hold (pos) and must not (neg).
struct Conj {
  std::vector<Handle> pos, neg;
};
// Alternatives. None: false; one empty one: true.
using Dnf = std::vector<Conj>;
inline constexpr std::size_t kMaxAlternatives = 256;

// Each alternative's atoms sorted once; contradictory alternatives dropped;
// an alternative that another's atoms imply (a superset) absorbed.
void simplify(Dnf& d);
// The conjunction of two formulas; an error beyond kMaxAlternatives.
Result<Dnf> product(const Dnf& a, const Dnf& b);
// The DNF of the formula term `templ` of pattern `p` under `values`
// (negated when `negated`), read off the template so that nothing is
// interned: static atoms are decided by `statics`, fluents become literals,
// and an atom the table does not hold is false.
Result<Dnf> dnf(const Task& task, const query::Pattern& p, const std::vector<Handle>& values, Handle templ,
                bool negated, const absl::flat_hash_set<Handle>& statics);

// The checks that read the state (an OrLink, NotLink or AndLink of atoms:
// a PDDL formula): the grounding's relaxation leaves them out (it would
// otherwise judge an AbsentLink inside by facts that need not hold
// together), and the operators fold them into preconditions.
bool reads_state(const atomspace::AtomTable& tab, const query::Pattern& p, const query::Check& ch);

}  // namespace atomplan::planner
