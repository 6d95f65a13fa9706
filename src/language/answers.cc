#include "language/english.h"

#include <map>

#include <algorithm>
#include <cctype>
#include <initializer_list>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "query/executor.h"
#include "query/matcher.h"
#include "query/pattern.h"

#include "language/words.h"

namespace atomplan::language {

namespace types = atomspace::types;
using atomspace::AtomSpace;
using atomspace::Handle;
using facts::concept_node;
using facts::evaluation;

namespace {

// The names that ground `var` in `body` (a pattern over the knowledge base).
std::vector<std::string> ask(const std::shared_ptr<AtomSpace>& kb, Handle body, Handle var) {
  std::vector<std::string> names;
  auto pattern = query::Pattern::compile(*kb, Handle(), body);
  if (!pattern) return names;
  int i = pattern->variable_index(var);
  for (const query::Grounding& g : query::find_groundings(*kb, *pattern)) {
    if (i >= 0 && g.values[static_cast<std::size_t>(i)]) names.emplace_back(kb->name(g.values[static_cast<std::size_t>(i)]));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    s += names[i];
    if (i + 2 < names.size()) s += ", ";
    if (i + 2 == names.size()) s += " and ";
  }
  return s;
}

}  // namespace

std::string answer(const Question& q, const std::shared_ptr<AtomSpace>& kb) {
  if (!q.also.empty()) {
    // About several objects: each one's answer; "Are A and B in the bin?"
    // is yes only when it is yes for every one.
    std::vector<std::string> subjects = {q.args[0]};
    subjects.insert(subjects.end(), q.also.begin(), q.also.end());
    std::string each;
    bool all = true;
    for (const std::string& x : subjects) {
      Question one{Question::Type::kWhere, {x}, {}};
      each += (each.empty() ? "" : " ") + answer(one, kb);
      if (q.type == Question::Type::kIsOn) all = all && answer(Question{q.type, {x, q.args[1]}, {}}, kb) == "Yes.";
      if (q.type == Question::Type::kIsHeld) all = all && answer(Question{q.type, {x}, {}}, kb) == "Yes.";
    }
    if (q.type == Question::Type::kWhere) return each;
    return (all ? "Yes. " : "No. ") + each;
  }
  // The question's pattern lives in a frame over the knowledge base, which
  // it leaves unchanged.
  std::shared_ptr<AtomSpace> f = AtomSpace::make_frame(kb);
  AtomSpace& s = *f;
  Handle x = s.add_node(types::kVariableNode, "$x");
  auto on = [&](Handle a, Handle b) { return evaluation(s, "on", {a, b}); };
  // Names as a person says them, with the preposition their place takes.
  auto say = [&](const std::string& n) {
    const Handle node = kb->find_node(types::kConceptNode, n);
    const Handle kind = kb->find_node(types::kConceptNode, "fixed-object");
    const bool fixed = node.valid() && kind.valid() && kb->find_link(types::kInheritanceLink, {node, kind}).valid();
    return spoken_name(n, fixed);
  };
  auto capital = [](std::string text) {
    if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    return text;
  };
  auto place = [&](const std::string& n) {
    const std::string w = say(n);
    return facts::preposition_of(w) + " " + w;
  };
  auto said = [&](const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const std::string& n : names) out.push_back(say(n));
    return list(out);
  };
  switch (q.type) {
    case Question::Type::kWhere: {
      auto below = ask(f, on(concept_node(s, q.args[0]), x), x);
      if (below.size() == 1) return capital(say(q.args[0])) + " is " + place(below[0]) + ".";
      if (!below.empty()) return capital(say(q.args[0])) + " is on " + said(below) + ".";
      const auto held = ask(f, evaluation(s, "in-hand", {x}), x);
      if (std::find(held.begin(), held.end(), q.args[0]) != held.end()) {
        return "The robot is holding " + say(q.args[0]) + ".";
      }
      return "I do not know where " + say(q.args[0]) + " is.";
    }
    case Question::Type::kWhatOn: {
      auto above = ask(f, on(x, concept_node(s, q.args[0])), x);
      if (above.empty()) return "Nothing is " + place(q.args[0]) + ".";
      return capital(said(above)) + (above.size() == 1 ? " is " : " are ") + place(q.args[0]) + ".";
    }
    case Question::Type::kIsOn: {
      auto below = ask(f, on(concept_node(s, q.args[0]), x), x);
      if (std::find(below.begin(), below.end(), q.args[1]) != below.end()) return "Yes.";
      if (below.size() == 1) return "No: " + say(q.args[0]) + " is " + place(below[0]) + ".";
      if (!below.empty()) return "No: " + say(q.args[0]) + " is on " + said(below) + ".";
      return "No.";
    }
    case Question::Type::kHolding: {
      auto held = ask(f, evaluation(s, "in-hand", {x}), x);
      if (held.empty()) return "The robot is holding nothing.";
      return "The robot is holding " + said(held) + ".";
    }
    case Question::Type::kIsHeld: {
      auto held = ask(f, evaluation(s, "in-hand", {x}), x);
      if (std::find(held.begin(), held.end(), q.args[0]) != held.end()) return "Yes.";
      if (held.empty()) return "No: the robot is holding nothing.";
      return "No: the robot is holding " + said(held) + ".";
    }
    case Question::Type::kWhichOn: {
      Handle body = s.add_link(types::kAndLink, {s.add_link(types::kInheritanceLink, {x, concept_node(s, q.args[0])}),
                                                 on(x, concept_node(s, q.args[1]))});
      auto which = ask(f, body, x);
      if (which.empty()) return "No " + q.args[0] + " is " + place(q.args[1]) + ".";
      return capital(said(which)) + (which.size() == 1 ? " is " : " are ") + place(q.args[1]) + ".";
    }
  }
  return "";
}

std::string question_atomese(const Question& q) {
  if (!q.also.empty()) {
    std::string all = question_atomese(Question{q.type, q.args, {}});
    for (const std::string& x : q.also) {
      std::vector<std::string> args = q.args;
      args[0] = x;
      all += " " + question_atomese(Question{q.type, args, {}});
    }
    return all;
  }
  auto c = [](const std::string& n) { return "(Concept \"" + n + "\")"; };
  auto on = [](const std::string& a, const std::string& b) {
    return "(Evaluation (Predicate \"on\") (List " + a + " " + b + "))";
  };
  const std::string x = "(Variable \"$x\")";
  switch (q.type) {
    case Question::Type::kWhere: return "(Get " + on(c(q.args[0]), x) + ")";
    case Question::Type::kWhatOn: return "(Get " + on(x, c(q.args[0])) + ")";
    case Question::Type::kIsOn: return "(Satisfaction " + on(c(q.args[0]), c(q.args[1])) + ")";
    case Question::Type::kHolding: return "(Get (Evaluation (Predicate \"in-hand\") " + x + "))";
    case Question::Type::kIsHeld: return "(Satisfaction (Evaluation (Predicate \"in-hand\") " + c(q.args[0]) + "))";
    case Question::Type::kWhichOn:
      return "(Get (And (Inheritance " + x + " " + c(q.args[0]) + ") " + on(x, c(q.args[1])) + "))";
  }
  return "";
}

}  // namespace atomplan::language
