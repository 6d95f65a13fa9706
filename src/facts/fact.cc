#include "facts/fact.h"

#include <algorithm>
#include <cctype>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "atomspace/types.h"
#include "query/executor.h"

namespace atomplan::facts {
namespace types = atomspace::types;
using atomspace::AtomSpace;
using atomspace::Handle;

Handle concept_node(AtomSpace& kb, const std::string& name) { return kb.add_node(types::kConceptNode, name); }

Handle evaluation(AtomSpace& kb, const std::string& predicate, std::vector<Handle> args) {
  Handle p = kb.add_node(types::kPredicateNode, predicate);
  Handle arg = args.size() == 1 ? args[0] : kb.add_link(types::kListLink, std::move(args));
  return kb.add_link(types::kEvaluationLink, {p, arg});
}

std::string spoken_name(const std::string& name, bool fixed) {
  const bool identifier =
      std::any_of(name.begin(), name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  const bool lower_word = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || c == '-';
  });
  if (identifier || (!fixed && !lower_word)) return name;
  // RedBin -> "the red bin", red-gear -> "the red gear", workbench -> "the workbench".
  std::string words;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '-' || c == '_') {
      words += ' ';
    } else if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0 && words.back() != ' ') words += ' ';
      words += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      words += c;
    }
  }
  return "the " + words;
}

std::string preposition_of(const std::string& spoken) {
  const std::size_t at = spoken.rfind(' ');
  const std::string last = spoken.substr(at == std::string::npos ? 0 : at + 1);
  for (const char* c : {"bin", "box", "crate", "basket", "drawer", "bag", "container", "bowl", "cup", "tray"}) {
    if (last == c) return "in";
  }
  return "on";
}

std::string step_sentence(const std::string& action, const std::vector<std::string>& args,
                          const std::function<bool(const std::string&)>& fixed) {
  auto say = [&](std::size_t i) { return spoken_name(args[i], fixed(args[i])); };
  if (args.size() == 2 && (action == "unstack" || action == "pickup")) {
    const std::string from = say(1);
    return "Take " + say(0) + (action == "unstack" ? " off " : preposition_of(from) == "in" ? " out of " : " off ") +
           from + ".";
  }
  if (args.size() == 2 && (action == "place" || action == "stack")) {
    const std::string to = say(1);
    return std::string(action == "stack" ? "Stack " : "Put ") + say(0) + " " + preposition_of(to) + " " + to + ".";
  }
  std::string s = action + "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
  return s + ")";
}

std::function<bool(const std::string&)> fixed_objects_in(const AtomSpace& kb) {
  return [&kb](const std::string& name) {
    const Handle x = kb.find_node(types::kConceptNode, name);
    const Handle kind = kb.find_node(types::kConceptNode, "fixed-object");
    return x.valid() && kind.valid() && kb.find_link(types::kInheritanceLink, {x, kind}).valid();
  };
}

std::string Fact::to_string() const {
  std::string s = predicate + "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
  return s + ")";
}


Handle fact_atom(AtomSpace& kb, const Fact& f) {
  if (f.predicate == "on" && f.args.size() == 2) return evaluation(kb, "on", {concept_node(kb, f.args[0]), concept_node(kb, f.args[1])});
  if (f.predicate == "is-a" && f.args.size() == 2) {
    return kb.add_link(types::kInheritanceLink, {concept_node(kb, f.args[0]), concept_node(kb, f.args[1])});
  }
  if ((f.predicate == "in-hand" || f.predicate == "clear") && f.args.size() == 1) {
    return evaluation(kb, f.predicate, {concept_node(kb, f.args[0])});
  }
  if (f.predicate == "hand-free") return evaluation(kb, "hand-free", {concept_node(kb, "robot")});
  return Handle();
}

std::optional<Fact> atom_fact(const atomspace::AtomView& kb, Handle h) {
  if (!kb.contains(h) || kb.is_node(h)) return std::nullopt;
  auto out = kb.outgoing(h);
  auto concept_name = [&](Handle x) -> std::optional<std::string> {
    if (kb.type(x) != types::kConceptNode) return std::nullopt;
    return std::string(kb.name(x));
  };
  if (kb.type(h) == types::kInheritanceLink && out.size() == 2) {
    auto a = concept_name(out[0]), b = concept_name(out[1]);
    if (a && b) return Fact{"is-a", {*a, *b}};
    return std::nullopt;
  }
  if (kb.type(h) != types::kEvaluationLink || out.size() != 2 || kb.type(out[0]) != types::kPredicateNode) {
    return std::nullopt;
  }
  const std::string pred(kb.name(out[0]));
  if (pred == "on" && kb.type(out[1]) == types::kListLink && kb.outgoing(out[1]).size() == 2) {
    auto a = concept_name(kb.outgoing(out[1])[0]), b = concept_name(kb.outgoing(out[1])[1]);
    if (a && b) return Fact{"on", {*a, *b}};
  }
  if (pred == "in-hand" || pred == "clear") {
    if (auto a = concept_name(out[1])) return Fact{pred, {*a}};
  }
  if (pred == "hand-free") return Fact{"hand-free", {}};
  return std::nullopt;
}

Result<FactFile> read_fact_file(const std::string& path) {
  Result<std::string> text = atomese::read_file(path);
  if (!text) return text.error();
  return read_fact_text(text.value(), path);
}

Result<FactFile> read_fact_text(std::string_view text, const std::string& path) {
  AtomSpace kb;
  // Facts and a goal are atoms: nothing in them is run (a query there would
  // run without the request's limits, under the service's lock).
  atomese::Evaluator eval(kb, [](AtomSpace&, Handle, bool) -> Result<atomspace::Value> {
    return Error{"facts and goals are atoms: (cog-execute! ...) and (cog-evaluate! ...) are not run here"};
  });
  std::vector<Handle> top;
  eval.set_top_level_sink([&](Handle h) { top.push_back(h); });
  if (Status st = eval.load_string(text, path); !st) return st.error();
  FactFile file;
  for (Handle h : top) {
    if (kb.type(h) == types::kDefineLink) {
      if (kb.name(kb.outgoing(h)[0]) != "goal") continue;
      Handle body = kb.outgoing(h)[1];
      std::vector<Handle> parts{body};
      if (kb.type(body) == types::kAndLink) parts.assign(kb.outgoing(body).begin(), kb.outgoing(body).end());
      for (Handle g : parts) {
        auto f = atom_fact(kb, g);
        // Refused, not dropped: a goal the operator's facts cannot say (a
        // variable, an AbsentLink, another predicate) would change its meaning.
        if (!f) return Error{"the goal holds " + atomese::write_compact(kb, g) + ", which is not an operator's fact", path};
        file.goal.push_back(*f);
      }
    } else if (auto f = atom_fact(kb, h)) {
      file.facts.push_back(*f);
    }
  }
  return file;
}

Result<std::shared_ptr<planner::Task>> fact_task(const std::string& domain, const std::vector<Fact>& facts,
                                                 const std::vector<Fact>& goal) {
  auto kb = std::make_shared<AtomSpace>();
  atomese::Evaluator eval(*kb, query::cog_execute());
  std::vector<Handle> top;
  eval.set_top_level_sink([&](Handle h) { top.push_back(h); });
  if (Status st = eval.load_file(domain); !st) return st.error();
  for (const Fact& f : facts) top.push_back(fact_atom(*kb, f));
  std::vector<Handle> g;
  for (const Fact& f : goal) g.push_back(fact_atom(*kb, f));
  top.push_back(kb->add_link(types::kDefineLink, {kb->add_node(types::kDefinedPredicateNode, "goal"),
                                                  kb->add_link(types::kAndLink, std::move(g))}));
  return planner::make_task(std::move(kb), top);
}

}  // namespace atomplan::facts
