#include "language/meaning.h"

#include <map>

#include <algorithm>
#include <cctype>
#include <initializer_list>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "query/executor.h"
#include "query/matcher.h"
#include "query/pattern.h"

namespace atomplan::language {
namespace {

namespace types = atomspace::types;

enum class Support { kNone, kOn, kUnder };

// A preposition of support, and what it says.
Support support(Reader& r, int p) {
  const std::string& b = r.base(p);
  if (one_of(b, {"on", "onto", "upon", "in", "into", "inside", "atop", "to"})) return Support::kOn;
  if (one_of(b, {"under", "beneath", "below", "underneath"})) return Support::kUnder;
  if (b == "of") {  // "on top of"
    std::vector<int> id = r.idiom(p);
    bool top = false, on = false;
    for (int i : id) top = top || r.base(i) == "top", on = on || r.base(i) == "on";
    if (top && on) {
      for (int i : id) r.use(i);
      return Support::kOn;
    }
  }
  return Support::kNone;
}

// The object of a preposition.
std::optional<std::string> prep_object(Reader& r, int p) { return r.name(r.right(p, "J")); }

// Where a command or wish puts its object: the first preposition of support
// after the verb or the object; "from" phrases are read and set aside.
std::optional<std::string> destination(Reader& r, int verb, int object) {
  std::vector<int> preps;
  for (const char* h : {"MV", "P"}) {
    for (int p : r.linkage().linked_right(verb, h)) preps.push_back(p);
  }
  if (object >= 0) {
    for (int p : r.linkage().linked_right(object, "M")) preps.push_back(p);
  }
  std::optional<std::string> to;
  for (int p : preps) {
    if (r.base(p) == "from") {
      r.use(p);
      if (!prep_object(r, p)) return std::nullopt;
      continue;
    }
    if (support(r, p) != Support::kOn || to) continue;
    r.use(p);
    to = prep_object(r, p);
  }
  return to;
}

}  // namespace

// "X is on Y", "X is a K", "X is clear", "the robot is holding X", ...
std::optional<Meaning> declarative(Reader& r, bool as_goal) {
  if (r.question_mark()) return std::nullopt;
  int v = r.right(0, "WV");
  if (v < 0) return std::nullopt;
  int s = r.left(v, "S");
  auto subjects = r.names(s);
  if (!subjects) return std::nullopt;
  r.use(v);
  bool negated = false;
  for (const char* h : {"EB", "N"}) {
    for (int n : r.linkage().linked_right(v, h)) {
      if (r.base(n) == "not") negated = true, r.use(n);
    }
  }
  Meaning m;
  m.kind = negated ? SentenceKind::kRetraction : as_goal ? SentenceKind::kGoal : SentenceKind::kFact;
  const bool robot = subjects->size() == 1 && is_robot(subjects->front());
  const std::string& verb = r.base(v);
  if (one_of(verb, {"is", "are"})) {
    if (int p = r.right(v, "P"); p >= 0) {
      r.use(p);
      const std::string& pb = r.base(p);
      if (pb == "holding") {
        auto x = r.name(r.right(p, "O"));
        if (!robot || !x) return std::nullopt;
        m.facts.push_back({"in-hand", {*x}});
        return m;
      }
      if (pb == "clear") {
        for (const std::string& x : *subjects) m.facts.push_back({"clear", {x}});
        return m;
      }
      if (one_of(pb, {"empty", "free"})) {
        if (!robot) return std::nullopt;
        m.facts.push_back({"hand-free", {}});
        return m;
      }
      Support sup = support(r, p);
      auto y = prep_object(r, p);
      if (sup == Support::kNone || !y) return std::nullopt;
      for (const std::string& x : *subjects) {
        if (sup == Support::kOn) m.facts.push_back({"on", {x, *y}});
        if (sup == Support::kUnder) m.facts.push_back({"on", {*y, x}});
      }
      return m;
    }
    if (int o = r.right(v, "O"); o >= 0) {
      auto kind = r.name(o);
      if (!kind) return std::nullopt;
      std::string k = *kind;
      if (verb == "are" && k.size() > 1 && k.back() == 's') k.pop_back();  // "objects" -> object
      for (const std::string& x : *subjects) m.facts.push_back({"is-a", {x, k}});
      return m;
    }
    return std::nullopt;
  }
  if (one_of(verb, {"holds", "has", "hold", "have"}) && robot) {
    auto x = r.name(r.right(v, "O"));
    if (!x) return std::nullopt;
    m.facts.push_back({"in-hand", {*x}});
    return m;
  }
  return std::nullopt;
}

// "Put X on Y", "Move X from A to Y", "Pick up X", "I want X on Y".
std::optional<Meaning> command(Reader& r) {
  if (r.question_mark()) return std::nullopt;
  int v = r.right(0, "Wg");
  if (v < 0) v = r.right(0, "Wi");
  if (v < 0) {  // "I want X on Y"
    int w = r.right(0, "WV");
    if (w < 0 || r.base(w) != "want") return std::nullopt;
    int s = r.left(w, "S");
    if (s < 0 || r.base(s) != "i") return std::nullopt;
    r.use(s);
    v = w;
  } else if (!one_of(r.base(v), {"put", "stack", "place", "set", "move", "pick", "lay", "bring"})) {
    return std::nullopt;
  }
  r.use(v);
  int o = r.right(v, "O");
  auto x = r.names(o);
  if (!x) return std::nullopt;
  Meaning m;
  m.kind = SentenceKind::kGoal;
  if (r.base(v) == "pick") {
    int up = r.right(v, "K");
    if (up < 0 || r.base(up) != "up" || x->size() != 1) return std::nullopt;
    r.use(up);
    m.facts.push_back({"in-hand", {x->front()}});
    return m;
  }
  auto y = destination(r, v, o);
  if (!y) return std::nullopt;
  for (const std::string& n : *x) m.facts.push_back({"on", {n, *y}});
  return m;
}

std::optional<Meaning> question(Reader& r) {
  Meaning m;
  m.kind = SentenceKind::kQuestion;
  if (int w = r.right(0, "Wq"); w >= 0 && r.base(w) == "where") {  // Where is X?
    int v = r.right(w, "Q");
    if (v < 0) return std::nullopt;
    r.use(w), r.use(v);
    auto x = r.name(r.right(v, "SI"));
    if (!x) return std::nullopt;
    m.question = Question{Question::Type::kWhere, {*x}};
    return m;
  }
  if (int v = r.right(0, "Qd"); v >= 0 && one_of(r.base(v), {"is", "are"})) {  // Is X on Y?
    r.use(v);
    int xs = r.right(v, "SI");
    auto x = r.name(xs);
    if (!x) return std::nullopt;
    std::vector<int> preps = r.linkage().linked_right(xs, "M");
    for (int p : r.linkage().linked_right(v, "P")) preps.push_back(p);
    for (int p : preps) {
      Support s = support(r, p);
      if (s == Support::kNone) continue;
      r.use(p);
      auto y = prep_object(r, p);
      if (!y) return std::nullopt;
      if (is_robot(*y)) {  // "Is X in the gripper?": held, not on a thing called gripper
        if (s != Support::kOn) return std::nullopt;
        m.question = Question{Question::Type::kIsHeld, {*x}};
        return m;
      }
      m.question = s == Support::kOn ? Question{Question::Type::kIsOn, {*x, *y}}
                                     : Question{Question::Type::kIsOn, {*y, *x}};
      return m;
    }
    return std::nullopt;
  }
  int q = r.right(0, "Ws");
  if (q < 0) return std::nullopt;
  r.use(q);
  if (r.base(q) == "what") {
    int v = r.right(q, "S");
    if (v < 0) return std::nullopt;
    r.use(v);
    if (int p = r.right(v, "P"); p >= 0 && support(r, p) == Support::kOn) {  // What is on Y?
      r.use(p);
      auto y = prep_object(r, p);
      if (!y) return std::nullopt;
      m.question = Question{Question::Type::kWhatOn, {*y}};
      return m;
    }
    // What is the robot holding?
    for (const char* h : {"O", "S"}) {
      int s = r.right(v, h);
      if (s < 0) continue;
      auto who = r.name(s);
      if (!who || !is_robot(*who)) return std::nullopt;
      for (const char* hh : {"M", "P"}) {
        int g = r.right(s, hh);
        if (g < 0) g = r.right(v, hh);
        if (g >= 0 && r.base(g) == "holding") {
          r.use(g);
          m.question = Question{Question::Type::kHolding, {}};
          return m;
        }
      }
    }
    return std::nullopt;
  }
  if (r.base(q) == "which") {  // Which Ks are in Y?
    int n = r.right(q, "D");
    if (n < 0) n = r.right(q, "Dmc");
    auto kind = r.name(n);
    if (!kind) return std::nullopt;
    int v = r.right(n, "S");
    if (v < 0) return std::nullopt;
    r.use(v);
    int p = r.right(v, "P");
    if (p < 0 || support(r, p) != Support::kOn) return std::nullopt;
    r.use(p);
    auto y = prep_object(r, p);
    if (!y) return std::nullopt;
    std::string k = *kind;
    if (r.base(v) == "are" && k.size() > 1 && k.back() == 's') k.pop_back();
    m.question = Question{Question::Type::kWhichOn, {k, *y}};
    return m;
  }
  return std::nullopt;
}

}  // namespace atomplan::language
