// Facts in the operator's vocabulary (domains/manipulation.scm): on, is-a,
// in-hand, clear and hand-free, by name; their atoms; the facts and goal of
// an Atomese file; and a planning task made of facts. Shared by the English
// interface, perception, the simulated world and pictures, none of which
// needs the others for it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atomspace/atomspace.h"
#include "planner/task/task.h"
#include "atomplan/result.h"

namespace atomplan::facts {

// A fact: predicate on, is-a, in-hand, clear or hand-free, with its
// arguments (names).
struct Fact {
  std::string predicate;
  std::vector<std::string> args;
  bool operator==(const Fact&) const = default;
  std::string to_string() const;  // "on(SnapRing1, SnapRing2)"
};

// (Concept name), and (Evaluation (Predicate predicate) arg) with the one
// argument, or a ListLink of several: the atoms facts are made of.
atomspace::Handle concept_node(atomspace::AtomSpace& kb, const std::string& name);
atomspace::Handle evaluation(atomspace::AtomSpace& kb, const std::string& predicate,
                             std::vector<atomspace::Handle> args);

// The atom of a fact:
// (Evaluation (Predicate "on") (List (Concept X) (Concept Y))),
// (Inheritance (Concept X) (Concept K)), (Evaluation (Predicate "in-hand")
// (Concept X)), (Evaluation (Predicate "clear") (Concept X)),
// (Evaluation (Predicate "hand-free") (Concept "robot")).
atomspace::Handle fact_atom(atomspace::AtomSpace& kb, const Fact& f);
// The fact an atom states, if it is one of those shapes.
std::optional<Fact> atom_fact(const atomspace::AtomView& kb, atomspace::Handle h);

// What the operator told, with the sentence each fact came from: the state
// of a conversation (language/dialogue.h) as a knowledge base keeps it
// (persist/belief.h).
struct SaidFact {
  Fact fact;
  std::string sentence;
  bool operator==(const SaidFact&) const = default;
};
struct Belief {
  std::vector<SaidFact> facts, goal;
  bool operator==(const Belief&) const = default;
};

// The facts of an Atomese file (every top-level atom of the shapes above)
// and its goal, (DefineLink (DefinedPredicate "goal") (And ...)).
struct FactFile {
  std::vector<Fact> facts, goal;
};
Result<FactFile> read_fact_file(const std::string& path);
// The same from text; `name` is used in error messages.
Result<FactFile> read_fact_text(std::string_view text, const std::string& name);

// A name as a person says it: "the red bin" for RedBin when it is a fixed
// object, "the red gear" for red-gear, "the workbench"; identifiers with
// digits (SnapRing1) and other proper names as written.
std::string spoken_name(const std::string& name, bool fixed);
// The preposition of a place by its spoken name: "in" a bin, box, crate,
// basket, tray ...; "on" anything else.
std::string preposition_of(const std::string& spoken);
// A plan step in English ("Take SnapRing1 off SnapRing2.", "Put BearingSleeve1
// in the green bin."), for the manipulation actions (pickup, place, stack,
// unstack); another action as "name(args)". `fixed` says which names are fixed
// objects.
std::string step_sentence(const std::string& action, const std::vector<std::string>& args,
                          const std::function<bool(const std::string&)>& fixed);

// Which names `kb` says are fixed objects, (Inheritance (Concept X) (Concept
// "fixed-object")), for step_sentence. `kb` must outlive the function.
std::function<bool(const std::string&)> fixed_objects_in(const atomspace::AtomSpace& kb);

// A planning task: the Atomese `domain` file's actions, `facts` as the
// initial state and `goal` as (DefineLink (DefinedPredicate "goal") (And ...)).
Result<std::shared_ptr<planner::Task>> fact_task(const std::string& domain, const std::vector<Fact>& facts,
                                                 const std::vector<Fact>& goal);

}  // namespace atomplan::facts
