// Alpha-equivalent scope links are one atom, as in OpenCog's AtomSpace.
//
// OpenCog's AtomSpace holds one copy of a GetLink, BindLink, QueryLink,
// MeetLink, PutLink, LambdaLink or SatisfactionLink up to the renaming of
// its bound variables: adding `(Get (Variable "$a") ...)` after the same query
// with `$x` gives back the first atom, whose variables are `$x`. AlphaIndex
// keeps that one copy for the Atomese reader (`run`, the shell). The planner
// reads each action's query as written (its parameters name its variables).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <absl/container/flat_hash_map.h>

#include "atomspace/atomspace.h"

namespace atomplan::query {

using atomspace::AtomSpace;
using atomspace::AtomView;
using atomspace::Handle;

// A key that two scope links share exactly when they are alpha-equivalent
// (bound variables named by their place in OpenCog's variable order); none
// for atoms that bind no variables.
std::optional<std::string> alpha_key(const AtomView& view, Handle h);

class AlphaIndex {
 public:
  // The space's copy of `h` up to alpha-equivalence: `h` itself when it is
  // the first, else the earlier copy (a fresh `h` is then taken out of the
  // space again, as OpenCog never adds it).
  Handle representative(AtomSpace& space, Handle h);

 private:
  absl::flat_hash_map<std::string, Handle> first_;
};

// A canonicalizer for the Atomese reader (atomese::Evaluator) that keeps one
// AlphaIndex for as long as the reader lives.
std::function<Handle(AtomSpace&, Handle)> alpha_representatives();

}  // namespace atomplan::query
