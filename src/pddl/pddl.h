// PDDL in: STRIPS domains and problems read into the same Atomese actions
// (QueryLinks) and problem atoms that an Atomese file gives, so that a PDDL
// task runs through the same planner.
//
// Supported: :strips, :typing (with `either`), :negative-preconditions,
// :equality, constants. An object of type T gets (Inheritance (Concept o)
// (Concept T)) for T and each supertype; a fact (p a b) becomes
// (Evaluation (Predicate "p") (List (Concept "a") (Concept "b"))); an action
// becomes (DefineLink (DefinedSchema "name") (QueryLink ...)) with its typed
// parameters, positive preconditions in a PresentLink, negative ones as
// AbsentLinks, (= x y) as EqualLink, and effects as atoms and DeleteLinks.
// PDDL is case-insensitive: names are read in lower case. Errors name
// file:line:column; an unsupported requirement or construct is named.
#pragma once

#include <string>
#include <vector>

#include "atomspace/atomspace.h"
#include "atomplan/result.h"
#include "atomplan/stop.h"

namespace atomplan::pddl {

// Reads `domain_file` and `problem_file` into `kb`; returns the top-level
// atoms (facts, definitions, declarations) for planner::make_task. `stop`
// (optional) is polled while quantifiers expand: a stop is an Error whose
// `limit` is set.
Result<std::vector<atomspace::Handle>> translate(atomspace::AtomSpace& kb, const std::string& domain_file,
                                                 const std::string& problem_file, const StopFlag* stop = nullptr);

// True when `path` names a PDDL file (by its extension).
// The same from the files' texts; the names are for messages.
Result<std::vector<atomspace::Handle>> translate_text(atomspace::AtomSpace& kb, std::string domain_text,
                                                      std::string problem_text, const std::string& domain_name,
                                                      const std::string& problem_name, const StopFlag* stop = nullptr);

bool is_pddl_file(const std::string& path);

}  // namespace atomplan::pddl
