// A task built in code (atomplan/planner.h's TaskBuilder): its atoms are
// made as the Atomese reader would make them, then the task is made of them
// as of a file's.
#include <memory>
#include <string>
#include <vector>

#include "atomese/reader.h"
#include "atomplan/planner.h"
#include "atomspace/types.h"
#include "planner/task/task.h"
#include "query/executor.h"

namespace atomplan::planner {
namespace {

namespace types = atomspace::types;
using atomspace::AtomSpace;
using atomspace::Handle;

Result<Handle> make_atom(AtomSpace& kb, const Atom& a, int depth = 0) {
  if (depth > 1000) return Error{"an atom built in code nests deeper than 1,000 levels"};
  const auto type = atomspace::TypeRegistry::instance().find(a.type);
  if (!type) {
    return Error{"unknown atom type '" + a.type + "' (did you mean " +
                 atomspace::TypeRegistry::instance().nearest(a.type) + "?)"};
  }
  const bool node = atomspace::TypeRegistry::instance().is_node(*type);
  if (node != !a.is_link) {
    return Error{"'" + a.type + "' is a " + (node ? "node" : "link") + " type, built as a " +
                 (a.is_link ? "link" : "node")};
  }
  if (node) return kb.add_node(*type, a.name);
  std::vector<Handle> out;
  for (const Atom& o : a.outgoing) {
    Result<Handle> h = make_atom(kb, o, depth + 1);
    if (!h) return h.error();
    out.push_back(h.value());
  }
  try {
    return kb.add_link(*type, out);
  } catch (const atomspace::AtomSpaceError& e) {
    return Error{e.what()};
  }
}

}  // namespace

TaskBuilder& TaskBuilder::domain_file(std::string path) {
  domain_path_ = std::move(path);
  domain_text_.clear();
  return *this;
}

TaskBuilder& TaskBuilder::domain_text(std::string atomese, std::string name) {
  domain_text_ = std::move(atomese);
  domain_name_ = std::move(name);
  domain_path_.clear();
  return *this;
}

TaskBuilder& TaskBuilder::fact(Atom atom) {
  facts_.push_back(std::move(atom));
  return *this;
}

TaskBuilder& TaskBuilder::goal(Atom atom) {
  goal_.push_back(std::move(atom));
  return *this;
}

Atom TaskBuilder::predicate(const std::string& predicate, const std::vector<std::string>& args) {
  std::vector<Atom> concepts;
  for (const std::string& a : args) concepts.push_back(Atom::node("ConceptNode", a));
  Atom arg = concepts.size() == 1 ? concepts[0] : Atom::link("ListLink", std::move(concepts));
  return Atom::link("EvaluationLink", {Atom::node("PredicateNode", predicate), std::move(arg)});
}

Atom TaskBuilder::is_a(const std::string& x, const std::string& kind) {
  return Atom::link("InheritanceLink", {Atom::node("ConceptNode", x), Atom::node("ConceptNode", kind)});
}

Result<std::shared_ptr<Task>> TaskBuilder::build() const {
  if (domain_path_.empty() && domain_text_.empty()) return Error{"the task has no domain: give domain_file or domain_text"};
  if (goal_.empty()) return Error{"the task has no goal: give it goal atoms"};
  auto kb = std::make_shared<AtomSpace>();
  atomese::Evaluator eval(*kb, query::cog_execute());
  std::vector<Handle> top;
  eval.set_top_level_sink([&](Handle h) { top.push_back(h); });
  Status loaded = domain_path_.empty() ? eval.load_string(domain_text_, domain_name_) : eval.load_file(domain_path_);
  if (!loaded) return loaded.error();
  for (const Atom& f : facts_) {
    Result<Handle> h = make_atom(*kb, f);
    if (!h) return h.error();
    top.push_back(h.value());
  }
  std::vector<Handle> goal;
  for (const Atom& g : goal_) {
    Result<Handle> h = make_atom(*kb, g);
    if (!h) return h.error();
    goal.push_back(h.value());
  }
  try {
    top.push_back(kb->add_link(types::kDefineLink, {kb->add_node(types::kDefinedPredicateNode, "goal"),
                                                    kb->add_link(types::kAndLink, goal)}));
  } catch (const atomspace::AtomSpaceError& e) {
    return Error{std::string(e.what()) + " (the domain defines a goal of its own)"};
  }
  return make_task(std::move(kb), top);
}

}  // namespace atomplan::planner
