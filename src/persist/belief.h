// The operator's facts and goal in a store, shared by every shell and robot
// that opens it: what one was told is there for the next.
//
// In Atomese, each fact is held by a MemberLink to (ConceptNode
// "atomplan:belief") -- a goal fact to (ConceptNode "atomplan:goal") -- with
// the sentence it came from as a StringValue at (PredicateNode
// "atomplan:said"):
//
//   (MemberLink
//     (EvaluationLink (PredicateNode "on")
//       (ListLink (ConceptNode "SnapRing1") (ConceptNode "SnapRing2")))
//     (ConceptNode "atomplan:belief"))
//
// Facts keep the order they were told in.
#pragma once

#include "facts/fact.h"
#include "persist/store.h"

namespace atomplan::persist {

Result<facts::Belief> read_belief(Store& store);
// Writes what changed from `before` to `after` (in the caller's transaction,
// if one is open), and counts the change in belief_version().
Status write_belief(Store& store, const facts::Belief& before, const facts::Belief& after);
// How many changes write_belief() made to the store, by any process: a
// reader that saw this number needs no new read while it stays.
Result<std::int64_t> belief_version(Store& store);

}  // namespace atomplan::persist
