// Value: what executing an atom can give back, as in OpenCog: an atom, a
// LinkValue (a list of atoms that is not itself an atom, e.g. the results of a
// QueryLink), a truth value, or nothing.
#pragma once

#include <vector>

#include "atomspace/handle.h"
#include "atomspace/truth_value.h"

namespace atomplan::atomspace {

struct Value {
  enum class Kind { kNone, kAtom, kLinkValue, kTruthValue };
  Kind kind = Kind::kNone;
  Handle atom;
  std::vector<Handle> items;
  TruthValue tv;

  static Value none() { return {}; }
  static Value of(Handle h) { return h ? Value{Kind::kAtom, h, {}, {}} : Value{}; }
  static Value link_value(std::vector<Handle> items) { return {Kind::kLinkValue, {}, std::move(items), {}}; }
  static Value truth(TruthValue tv) { return {Kind::kTruthValue, {}, {}, tv}; }
  bool is_atom() const { return kind == Kind::kAtom; }
};

}  // namespace atomplan::atomspace
