// PDDL out: an Atomese task written as a PDDL domain and problem, so that FF,
// Fast Downward or VAL can be run on atomplan's own problems.
//
// The mapping is the reverse of pddl.h's:
//   (Evaluation (Predicate "p") (List a b))  -> (p a b)
//   (Evaluation (Predicate "p") a)           -> (p a)
//   (Inheritance a (Concept "k"))            -> (k a)   (a static "kind" predicate)
//   any other link of nodes, e.g. (Member a b) -> (member a b)
// An action's declared variables are its PDDL parameters; its PresentLink
// members and plain clauses are positive preconditions, AbsentLinks negative
// ones, EqualLink / IdenticalLink (=); rewrite terms are add effects and
// DeleteLinks delete effects. A goal's variables become an `exists`; a
// variable that occurs only in an AbsentLink of the goal becomes
// (not (exists ...)). Names are made valid and unique PDDL names (PDDL is
// case-insensitive); a renaming is listed in a comment. What STRIPS cannot
// say (a ChoiceLink, an AlwaysLink, GreaterThanLink, nested links as
// arguments) is an error that names the atom.
#pragma once

#include <string>

#include "planner/task/task.h"
#include "atomplan/result.h"

namespace atomplan::pddl {

struct PddlTask {
  std::string domain;
  std::string problem;
};

// `domain_name` and `problem_name` name the PDDL domain and problem.
Result<PddlTask> export_task(const planner::Task& task, const std::string& domain_name,
                             const std::string& problem_name);

}  // namespace atomplan::pddl
