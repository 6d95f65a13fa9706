// Executor: what (cog-execute! X) does, with OpenCog's 2023 semantics.
//
//   GetLink      -> a SetLink of the groundings (a ListLink per grounding when
//                   there are several variables), added to the space;
//   BindLink     -> the rewrite instantiated per grounding, each added to the
//                   space, and the SetLink of the results, added too;
//   QueryLink    -> the same, returned as a LinkValue (not an atom);
//   MeetLink     -> the groundings as a LinkValue;
//   PutLink      -> the body with the values substituted (one per member of a
//                   SetLink of values), added to the space;
//   DeleteLink   -> in a rewrite or PutLink: removes the grounded atom;
//   SatisfactionLink and evaluable links (cog-evaluate!) -> a truth value;
//   a node named by a DefineLink -> its definition, executed;
//   anything else -> itself.
#pragma once

#include <functional>
#include <vector>

#include "atomspace/atomspace.h"
#include "atomspace/value.h"
#include "query/matcher.h"
#include "query/pattern.h"
#include "atomplan/result.h"

namespace atomplan::query {

using atomspace::AtomSpace;
using atomspace::Value;

Result<Value> execute(AtomSpace& space, Handle h);
Result<Value> evaluate(AtomSpace& space, Handle h);

// (cog-execute! X) and (cog-evaluate! X) for the Atomese reader:
//   atomese::Evaluator eval(space, query::cog_execute());
using CogExecute = std::function<Result<Value>(AtomSpace&, Handle, bool evaluate)>;
CogExecute cog_execute();

// The parts of a Get/Bind/Query/Meet/Satisfaction link.
struct QueryParts {
  Handle vardecl;                // may be undefined
  Handle body;
  std::vector<Handle> rewrites;  // empty for GetLink
};
Result<QueryParts> split_query(const AtomView& view, Handle query);

// Substitutes a grounding into `term` (OpenCog's instantiation), adding the
// result to `space`; returns undefined for a DeleteLink that deleted.
Handle instantiate(AtomSpace& space, const Pattern& pattern, const Grounding& g, Handle term);

}  // namespace atomplan::query
