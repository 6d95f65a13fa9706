// Pattern: a query body compiled for the matcher.
//
// compile() reads a variable declaration and a body the way OpenCog's
// PatternLink does (see docs/matcher.md):
//   - variables come from the declaration (VariableNode, GlobNode,
//     TypedVariableLink with TypeNode / TypeChoice, VariableList,
//     VariableSet); without one, every free variable of the body; with one, an
//     undeclared VariableNode is a constant;
//   - the body is one clause or an AndLink of clauses. Plain clauses and the
//     members of PresentLink must be found; AbsentLink, AlwaysLink, and the
//     evaluable clauses (EqualLink, IdenticalLink, GreaterThanLink, NotLink,
//     OrLink, SatisfactionLink) are checked once their variables are bound;
//     a ChoiceLink is a choice of alternatives.
// A Pattern is independent of any space once compiled and can be searched on
// many views (the planner compiles each action once).
#pragma once

#include <functional>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "atomspace/atomspace.h"
#include "atomplan/result.h"

namespace atomplan::query {

using atomspace::AtomView;
using atomspace::Handle;
using atomspace::Type;

struct Variable {
  Handle atom;              // the VariableNode or GlobNode
  bool glob = false;
  bool typed = false;       // false: any atom
  std::vector<Type> types;  // exact types allowed when typed (empty: none)
};

// A node of the compiled term tree. Terms are stored in one vector and refer
// to each other by index.
struct Term {
  enum class Kind : std::uint8_t { kConst, kVar, kLink, kChoice };
  Kind kind = Kind::kConst;
  bool unordered = false;
  bool has_glob = false;      // a direct child is a glob
  bool simple = false;        // no unordered link, glob or choice inside: one way to match
  Type type = 0;
  int var = -1;               // kVar: index into Pattern::variables
  Handle atom;                // the atom this term was compiled from
  std::vector<int> children;  // kLink: outgoing terms; kChoice: alternatives
  std::vector<int> vars;      // variables occurring inside, each once
};

// A leaf from which the search can climb to candidate atoms for a term: the
// (link term, child position) pairs from the term's root down to the leaf.
struct Anchor {
  int leaf = -1;  // a kConst or kVar term
  std::vector<std::pair<int, int>> path;
};

// A clause the search must ground: a plain clause, a PresentLink member, or a
// ChoiceLink, whose alternatives each have their own anchors.
struct Clause {
  int term = -1;
  std::vector<int> alternatives;              // the clause's own term, or the choices
  std::vector<std::vector<Anchor>> anchors;   // per alternative
  std::vector<int> vars;
};

// A clause that is evaluated, not searched: absent, always, or virtual.
struct Check {
  enum class Kind : std::uint8_t { kAbsent, kAlways, kEvaluate };
  Kind kind = Kind::kEvaluate;
  int term = -1;  // for kAbsent: the term that must not be found
  std::vector<int> vars;
};

class Pattern {
 public:
  // `vardecl` may be undefined (variables are then the body's free ones).
  // `scope` lists further atoms (e.g. the rewrite) searched for free variables
  // when there is no declaration.
  // `allow_unused`: a declared variable need not occur in the body (used to
  // test one clause of a larger query on its own).
  static Result<Pattern> compile(const AtomView& view, Handle vardecl, Handle body,
                                 const std::vector<Handle>& scope = {}, bool allow_unused = false);
  // A query as cog-execute! runs it: undeclared variables (or a VariableSet's)
  // in OpenCog's canonical order (query/opencog_order.h), which is the order
  // of the values in each result, and OpenCog's space semantics (below).
  static Result<Pattern> compile_as_opencog(const AtomView& view, Handle vardecl, Handle body,
                                            std::span<const Handle> rewrites);
  // Only the variables (for PutLink and LambdaLink), in OpenCog's order when
  // undeclared: no clauses are built. `also_scoped`: the terms after the body
  // (a PutLink's values), which OpenCog's order of a VariableSet counts.
  static Result<Pattern> variables_only(const AtomView& view, Handle vardecl, Handle body,
                                        std::span<const Handle> also_scoped = {});

  const std::vector<Variable>& variables() const { return vars_; }
  int variable_index(Handle var) const;
  const std::vector<Term>& terms() const { return terms_; }
  const std::vector<Clause>& clauses() const { return clauses_; }
  const std::vector<Check>& checks() const { return checks_; }
  // Mandatory clauses with no variables: they must simply be present.
  const std::vector<Handle>& constant_clauses() const { return constants_; }
  // No variables, and no checks but absences: a set of atoms that must be
  // present (constant_clauses) and some that must be absent.
  bool is_ground() const {
    if (!vars_.empty() || !clauses_.empty()) return false;
    for (const Check& ch : checks_) {
      if (ch.kind != Check::Kind::kAbsent) return false;
    }
    return true;
  }
  bool has_always() const { return has_always_; }
  bool has_globs() const { return has_globs_; }
  // True when one grounding may be reached by two search paths (choices,
  // unordered links, globs), so the search must remember what it reported.
  bool needs_dedup() const { return needs_dedup_; }
  // The same pattern without its AbsentLink and AlwaysLink checks: the
  // delete relaxation used to ground actions over a reachability fixpoint.
  Pattern without_negative_checks() const;
  // The same pattern without the checks `drop` names.
  Pattern without_checks(const std::function<bool(const Check&)>& drop) const;

  // OpenCog's reading of a query executed in a space that holds the query
  // itself (what cog-execute! does), which the planner (whose states do not
  // hold its queries) does not take:
  //   - an AbsentLink of a constant is satisfied (OpenCog drops constant
  //     clauses: the query's own atoms are in the space), and one of the same
  //     atom as a mandatory clause is dropped (one term, and mandatory);
  //   - a plain atom under an evaluable connective (OrLink, NotLink) is
  //     evaluated by its truth value, and an atom not in the space has the
  //     default one, (stv 1 0), which is true.
  void use_opencog_space_semantics();
  bool truth_value_evaluation() const { return tv_evaluation_; }

  // Evaluable checks without variables that no state can change (EqualLink,
  // IdenticalLink, GreaterThanLink of constants, and NotLink, AndLink, OrLink
  // of those) are decided now and taken out of the pattern; returns the ones
  // that are false (the pattern then has no grounding in any state).
  std::vector<Handle> fold_static_checks(const AtomView& view);

  // Anchors for searching any term of this pattern (computed on demand).
  std::vector<Anchor> anchors_of(int term) const;
  // Variables grounded by no mandatory clause: they range over the space.
  const std::vector<int>& implicit_variables() const { return implicit_; }
  // Do variables `a` and `b` belong to one connected part of the pattern
  // (clauses and absent/always checks that share variables; evaluated
  // checks do not connect)? OpenCog grounds each part on its own, and never
  // grounds a variable by a VariableNode of its own part.
  bool same_part(int a, int b) const {
    return part_[static_cast<std::size_t>(a)] == part_[static_cast<std::size_t>(b)];
  }

 private:
  friend class PatternCompiler;
  void find_parts();
  static Result<Pattern> compile(const AtomView& view, Handle vardecl, Handle body, const std::vector<Handle>& scope,
                                 bool allow_unused, std::span<const Handle> opencog_terms);
  std::vector<Variable> vars_;
  std::vector<Term> terms_;
  std::vector<Clause> clauses_;
  std::vector<Check> checks_;
  std::vector<Handle> constants_;
  std::vector<int> implicit_;
  std::vector<int> part_;  // per variable: its connected part
  bool has_always_ = false;
  bool has_globs_ = false;
  bool needs_dedup_ = false;
  bool tv_evaluation_ = false;
};

}  // namespace atomplan::query
