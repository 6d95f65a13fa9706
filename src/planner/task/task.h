// Task: a planning problem read from Atomese, with nothing of its domain in C++.
//
// load_task() reads a domain and a problem file into one knowledge base and
// finds in it:
//   - the actions: every (DefineLink (DefinedSchemaNode N) (QueryLink ...)),
//     compiled once; a QueryLink's rewrite terms are its effects, a DeleteLink
//     effect removes, any other adds; (Evaluation (Predicate "parameters")
//     (List (DefinedSchema N) (List vars...))) names the plan-step arguments
//     (default: every declared variable);
//   - the goal: (DefineLink (DefinedPredicateNode "goal") <pattern>);
//   - the facts: every top-level atom of the files that is not a definition
//     and has no variable. Facts that some effect could add or delete are
//     fluents (the state); the others are static and shared by all states.
// A State is the sorted list of its fluents' handles; StateView (state.h)
// shows static facts plus one state to the matcher.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "atomspace/atomspace.h"
#include "atomplan/planner.h"
#include "query/pattern.h"
#include "atomplan/result.h"

namespace atomplan::planner {

using atomspace::AtomSpace;
using atomspace::Handle;

using State = std::vector<Handle>;  // sorted by handle, no duplicates

// A conditional effect (PDDL's `when`, and `forall` over effects): a
// rewrite term of the action's QueryLink that is itself a BindLink, written
//   (BindLink (VariableList <its own variables>) <condition> <rewrite>...)
// with the action's variables free in it. Its condition is matched on the
// state before the step (every effect of a step sees the same state, as in
// PDDL), the action's variables bound; each grounding applies its rewrite's
// adds and DeleteLinks, with the step's own (an add wins over a delete).
struct ConditionalEffect {
  Handle atom;             // the BindLink
  query::Pattern pattern;  // the condition: the action's variables (untyped, prebound), then its own
  std::vector<Handle> adds, deletes;
  std::vector<int> outer;  // per variable of the action: its index in `pattern`
};

struct Action {
  std::string name;
  Handle schema;                 // the DefinedSchemaNode
  Handle query;                  // the QueryLink
  query::Pattern pattern;        // preconditions
  std::vector<Handle> adds;      // effect templates (with the action's variables)
  std::vector<Handle> deletes;   // the atoms inside the DeleteLinks
  std::vector<Handle> rewrites;  // the rewrite terms as written (paper search executes these)
  std::vector<int> parameters;   // indices into pattern.variables()
  std::vector<int> successors;   // actions that may follow (paper search); empty: any
  // Its cost, declared by (Evaluation (Predicate "cost") (List (DefinedSchema N) C)):
  // C a NumberNode, or one of the action's variables, bound to a NumberNode
  // by a precondition (PDDL's (increase (total-cost) (road-length ?a ?b))).
  double cost = 1;
  int cost_variable = -1;  // an index into pattern.variables(), or -1
  std::vector<ConditionalEffect> conditional;
};

// A plan step (atomplan/planner.h): Transition::action indexes Task::actions,
// its values are those of the action's pattern's variables.

struct Task {
  std::shared_ptr<AtomSpace> kb;
  std::vector<Action> actions;
  Handle goal_atom;              // the goal pattern's body
  query::Pattern goal;
  std::vector<Handle> static_goal_false;  // goal checks no state can make true, e.g. (Equal o1 o2)
  std::vector<Handle> static_facts;
  State initial;
  // Fact-shape templates: an atom is a fluent iff it matches one of these
  // (every effect atom, add or delete).
  std::vector<Handle> fluent_templates;
  // Declared constraints: predicates whose facts must not contradict.
  std::vector<Handle> functional, irreflexive, acyclic, at_most_one;

  bool has_costs = false;  // some action declares a cost (else every action costs 1)
  bool has_conditional_effects = false;
  // The searches add whole numbers: a step's cost in units of 1/cost_scale
  // (1, 10, 100 or 1000: the least that makes every cost the task can give
  // whole; costs finer than 0.001 are rounded to it), at most kMaxSearchCost.
  static constexpr int kMaxSearchCost = 1'000'000;
  int cost_scale = 1;

  bool is_fluent(Handle h) const;
  // What step `t` costs, and a plan.
  double cost(const Transition& t) const;
  double cost(const std::vector<Transition>& plan) const;
  // What step `t` costs the searches (cost(t) * cost_scale, rounded, at most
  // kMaxSearchCost).
  int search_cost(const Transition& t) const;
  long long search_cost(const std::vector<Transition>& plan) const;
  // Interns a fact built from an effect template and a grounding.
  Handle instantiate(const Action& a, const std::vector<Handle>& values, Handle templ) const;
  // The same with the variables of `p` (a conditional effect's).
  Handle instantiate(const query::Pattern& p, const std::vector<Handle>& values, Handle templ) const;
  // The atom `templ` becomes under `values` if the table holds it already,
  // else undefined (nothing is added: no fact can be an atom never made).
  Handle find_instance(const query::Pattern& p, const std::vector<Handle>& values, Handle templ) const;
  std::string step_text(const Action& a, const std::vector<Handle>& values) const;  // (stack (ConceptNode "a") ...)
  std::vector<Handle> step_args(const Action& a, const std::vector<Handle>& values) const;
  const Action* find_action(const std::string& name) const;
};

// A cost as plans show it: "12", "2.5".
std::string cost_text(double cost);

// load_task(), read_task() and parse_task() are atomplan/planner.h's.
// A task from a knowledge base that another front end (e.g. PDDL) filled;
// `top` are its top-level atoms (facts, DefineLinks, declarations).
Result<std::shared_ptr<Task>> make_task(std::shared_ptr<AtomSpace> kb, const std::vector<Handle>& top);

// True for the planner's own declarations among the facts: (Evaluation
// (Predicate K) ...) with K one of parameters, follows, cost, functional,
// irreflexive, acyclic, at-most-one.
bool is_declaration(const AtomSpace& kb, Handle fact);

// diagnose() is diagnose.h's.

}  // namespace atomplan::planner
