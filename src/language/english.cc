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

namespace atomplan::language {
namespace {

namespace types = atomspace::types;
using atomspace::AtomSpace;
using atomspace::Handle;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Letters and digits only, lower case: the key names are matched on.
std::string key(std::string_view s) {
  std::string k;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return k;
}

bool one_of(const std::string& s, std::initializer_list<std::string_view> options) {
  return std::any_of(options.begin(), options.end(), [&](std::string_view o) { return s == o; });
}

bool is_robot(const std::string& name) { return one_of(lower(name), {"robot", "gripper", "hand"}); }

// Reads one linkage: words are marked as they are explained.
class Reader {
 public:
  explicit Reader(const Linkage& l) : l_(l), used_(l.words.size(), 0) {
    for (std::size_t i = 0; i < l.words.size(); ++i) {
      const Word& w = l.words[i];
      if (w.wall || (one_of(w.base, {".", "?", "!", ";", ":"})) || (w.base == "," && w.subscript.empty())) used_[i] = 1;
    }
  }
  const Word& word(int i) const { return l_.words[static_cast<std::size_t>(i)]; }
  const std::string& base(int i) const { return word(i).base; }
  void use(int i) { used_[static_cast<std::size_t>(i)] = 1; }

  // The single word linked to the right (or left) of w by a link of type
  // `type`: its capitals ("S", "MV": Ss*s, MVp) or, with a subtype letter,
  // the label's beginning ("Wg", "Qd").
  int right(int w, std::string_view type) const { return find(w, type, true); }
  int left(int w, std::string_view type) const { return find(w, type, false); }
  bool question_mark() const {
    for (const Word& wd : l_.words) {
      if (wd.base == "?") return true;
    }
    return false;
  }

  // The names a noun phrase at word w stands for: one, or several joined by
  // "and" / commas. Determiners are dropped; adjectives and noun modifiers
  // join the head with '-' ("fixed object" -> fixed-object); proper-noun
  // compounds join without ("Blue Bin" -> BlueBin).
  std::optional<std::vector<std::string>> names(int w) {
    if (w < 0) return std::nullopt;
    const Word& wd = word(w);
    if ((wd.base == "and" || wd.base == ",") && wd.subscript.rfind('j', 0) == 0) {
      if (used_[static_cast<std::size_t>(w)]) return std::vector<std::string>{};
      use(w);
      std::vector<std::string> all;
      for (int m : l_.linked(w, "SJ")) {
        if (used_[static_cast<std::size_t>(m)]) continue;
        auto part = names(m);
        if (!part) return std::nullopt;
        all.insert(all.end(), part->begin(), part->end());
      }
      if (all.empty()) return std::nullopt;
      return all;
    }
    const bool noun = wd.capitalized || wd.subscript.empty() || wd.subscript.rfind('n', 0) == 0 ||
                      wd.entry.find("[?]") != std::string::npos;
    if (!noun || wd.wall || one_of(wd.base, {"i", "you", "it", "what", "which", "where"})) return std::nullopt;
    use(w);
    for (int d : determiners(w)) {
      if (!one_of(base(d), {"which", "what"})) use(d);  // a question's word is not an article
    }
    std::vector<int> compound, modifiers;
    std::vector<int> todo{w};
    while (!todo.empty()) {
      int x = todo.back();
      todo.pop_back();
      for (int g : l_.linked_left(x, "G")) {
        compound.push_back(g);
        todo.push_back(g);
        use(g);
        for (int d : determiners(g)) use(d);
      }
    }
    for (const char* h : {"A", "AN"}) {
      for (int a : l_.linked_left(w, h)) {
        modifiers.push_back(a);
        use(a);
      }
    }
    std::sort(compound.begin(), compound.end());
    std::sort(modifiers.begin(), modifiers.end());
    // The name's words, in the order written, stand together just before its
    // head: anything else between them (a comma of a list: "Base, Gear") is
    // another reading, and so is a conjunction or a punctuation mark
    // ("SnapRing1 and SnapRing2 is ..." names no "SnapRing1andSnapRing2") or a
    // proper-noun part after a modifier. A proper-noun compound part joins as
    // written ("Blue Bin" -> BlueBin), a modifier lower case with '-'
    // ("fixed object" -> fixed-object).
    std::string name;
    bool modified = false;
    for (int x = w - static_cast<int>(compound.size() + modifiers.size()); x < w; ++x) {
      const bool modifier = std::binary_search(modifiers.begin(), modifiers.end(), x);
      if (!modifier && !std::binary_search(compound.begin(), compound.end(), x)) return std::nullopt;
      const Word& part = word(x);
      if (one_of(part.base, {"and", "or", "nor", "but", ",", ";"}) || part.text.empty() ||
          !std::isalnum(static_cast<unsigned char>(part.text[0]))) {
        return std::nullopt;
      }
      if (modifier) {
        name += lower(part.text) + "-";
        modified = true;
      } else if (modified) {
        return std::nullopt;
      } else {
        name += part.text;
      }
    }
    name += modified ? lower(wd.text) : wd.text;
    return std::vector<std::string>{name};
  }

  // One name, or nothing.
  std::optional<std::string> name(int w) {
    auto n = names(w);
    if (!n || n->size() != 1) return std::nullopt;
    return n->front();
  }

  // The first word no rule used, or empty when all are explained.
  std::string unexplained() const {
    for (std::size_t i = 0; i < used_.size(); ++i) {
      if (!used_[i]) return l_.words[i].text;
    }
    return "";
  }

  // Words tied to w by Link Grammar's idiom links ("on top of").
  std::vector<int> idiom(int w) const {
    std::vector<int> out, todo{w};
    while (!todo.empty()) {
      int x = todo.back();
      todo.pop_back();
      for (const Link& k : l_.links) {
        if (k.label.empty() || k.label[0] != '_') continue;
        int other = k.left == x ? k.right : k.right == x ? k.left : -1;
        if (other >= 0 && std::find(out.begin(), out.end(), other) == out.end()) {
          out.push_back(other);
          todo.push_back(other);
        }
      }
    }
    return out;
  }

  const Linkage& linkage() const { return l_; }

  // The determiners of a noun: D, DG, Ds, Dmc ... links from its left.
  std::vector<int> determiners(int w) const {
    std::vector<int> out;
    for (const Link& k : l_.links) {
      if (k.right == w && !k.label.empty() && k.label[0] == 'D' && k.left < w) out.push_back(k.left);
    }
    return out;
  }

 private:
  int find(int w, std::string_view type, bool to_right) const {
    const bool subtype = std::any_of(type.begin(), type.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
    for (const Link& k : l_.links) {
      if ((to_right ? k.left : k.right) != w) continue;
      if (subtype ? k.label.rfind(type, 0) == 0 : k.head() == type) return to_right ? k.right : k.left;
    }
    return -1;
  }

  const Linkage& l_;
  std::vector<char> used_;
};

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

struct Meaning {
  SentenceKind kind = SentenceKind::kUnknown;
  std::vector<Fact> facts;
  std::optional<Question> question;
};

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

using facts::concept_node;
using facts::evaluation;

}  // namespace

std::string to_string(SentenceKind k) {
  switch (k) {
    case SentenceKind::kFact: return "fact";
    case SentenceKind::kGoal: return "goal";
    case SentenceKind::kQuestion: return "question";
    case SentenceKind::kRetraction: return "retraction";
    case SentenceKind::kUnknown: return "unknown";
  }
  return "unknown";
}

std::vector<std::string> split_sentences(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&]() {
    std::size_t a = cur.find_first_not_of(" \t\r\n");
    if (a != std::string::npos) {
      std::size_t b = cur.find_last_not_of(" \t\r\n");
      out.push_back(cur.substr(a, b - a + 1));
    }
    cur.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\n') {
      flush();
      continue;
    }
    cur += c;
    const bool end = c == '?' || c == '!' || (c == '.' && (i + 1 == text.size() || std::isspace(static_cast<unsigned char>(text[i + 1]))));
    if (end) flush();
  }
  flush();
  return out;
}

void Interpreter::set_known_names(std::vector<std::string> names) { known_ = std::move(names); }

std::string Interpreter::resolve(const std::string& name) const {
  const std::string k = key(name);
  for (const std::string& n : known_) {
    if (key(n) == k) return n;
  }
  return name;
}

std::optional<Interpretation> Interpreter::explain(const Linkage& l, bool as_goal, std::string& why) const {
  using Rule = std::optional<Meaning> (*)(Reader&, bool);
  static const Rule rules[] = {
      [](Reader& r, bool) { return question(r); },
      [](Reader& r, bool) { return command(r); },
      [](Reader& r, bool g) { return declarative(r, g); },
  };
  for (Rule rule : rules) {
    Reader r(l);
    std::optional<Meaning> m = rule(r, as_goal);
    if (!m) continue;
    std::string left = r.unexplained();
    if (!left.empty()) {
      if (why.empty()) why = "the word '" + left + "' is not part of anything I understand";
      continue;
    }
    Interpretation in;
    in.kind = m->kind;
    in.facts = m->facts;
    in.question = m->question;
    for (Fact& f : in.facts) {
      for (std::string& a : f.args) a = resolve(a);
    }
    if (in.question) {
      for (std::string& a : in.question->args) a = resolve(a);
    }
    return in;
  }
  return std::nullopt;
}

namespace {
// "A, B, C and D are ...": the pairs "A and B are ...", "C and D are ..." (an
// odd last name goes with the one before it); empty when the sentence does
// not start with a list of three or more one-word names.
std::vector<std::string> list_as_pairs(std::string_view sentence) {
  std::vector<std::string> tokens;
  std::string cur;
  for (char c : sentence) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!cur.empty()) tokens.push_back(std::move(cur)), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) tokens.push_back(cur);
  std::vector<std::string> names;
  std::size_t i = 0;
  while (i < tokens.size() && tokens[i].size() > 1 && tokens[i].back() == ',') {
    names.push_back(tokens[i].substr(0, tokens[i].size() - 1));
    ++i;
  }
  if (names.empty() || i >= tokens.size()) return {};
  if (tokens[i] != "and") names.push_back(tokens[i++]);
  if (i + 2 >= tokens.size() || tokens[i] != "and") return {};
  names.push_back(tokens[i + 1]);
  if (names.size() < 3) return {};
  for (std::size_t k = i + 2; k < tokens.size(); ++k) {
    if (tokens[k].find(',') != std::string::npos || tokens[k] == "and") return {};  // the rest holds a list itself
  }
  for (const std::string& n : names) {
    if (n.empty() || !std::isalnum(static_cast<unsigned char>(n[0]))) return {};
  }
  std::string rest;
  for (std::size_t k = i + 2; k < tokens.size(); ++k) rest += " " + tokens[k];
  std::vector<std::string> pairs;
  for (std::size_t k = 0; k + 1 < names.size(); k += 2) pairs.push_back(names[k] + " and " + names[k + 1] + rest);
  if (names.size() % 2 == 1) pairs.push_back(names[names.size() - 2] + " and " + names.back() + rest);
  return pairs;
}

// The sentence with each word that starts with a lower-case ASCII letter and
// is none of the words the rules read (verbs, prepositions, articles,
// pronouns, the robot's own nouns) capitalized; of the same length.
std::string capitalize_names(std::string_view sentence) {
  static const char* const kGrammar[] = {
      "a", "an", "the", "is", "are", "be", "am", "on", "in", "onto", "into", "of", "top", "under", "below", "beneath",
      "and", "or", "not", "no", "put", "place", "stack", "move", "pick", "up", "take", "from", "to", "i", "want",
      "where", "what", "which", "who", "holding", "hold", "holds", "robot", "gripper", "hand", "empty", "clear",
      "free", "nothing", "something", "object", "objects", "fixed", "fixed-object", "fixed-objects", "kind", "that",
      "this", "it", "there", "please", "now", "then", "first", "also", "anything", "everything", "all",
      "each", "every", "some", "any", "lift", "grab", "get", "set", "drop", "release", "unstack", "do", "does",
      "can", "should", "must", "you", "me", "my", "your", "thing", "things", "left", "right", "over", "with"};
  std::string out(sentence);
  std::size_t i = 0;
  while (i < out.size()) {
    while (i < out.size() && !std::isalnum(static_cast<unsigned char>(out[i]))) ++i;
    std::size_t j = i;
    while (j < out.size() && (std::isalnum(static_cast<unsigned char>(out[j])) || out[j] == '-')) ++j;
    if (j > i && std::islower(static_cast<unsigned char>(out[i]))) {
      std::string w = out.substr(i, j - i);
      if (std::none_of(std::begin(kGrammar), std::end(kGrammar), [&](const char* g) { return w == g; })) {
        out[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[i])));
      }
    }
    i = j;
  }
  return out;
}

bool valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size() || (n == 2 && c < 0xC2)) return false;
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    }
    i += n;
  }
  return true;
}

// What is refused before Link Grammar sees it (its tokenizer has fixed-size
// buffers), with the reason; empty when the sentence may be parsed.
std::string refusal(std::string_view s) {
  if (!valid_utf8(s)) return "the sentence is not valid UTF-8 text";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7f) {
      return "the sentence holds a control character (byte " + std::to_string(u) + ")";
    }
  }
  if (s.size() > Interpreter::kMaxSentenceBytes) {
    return "the sentence is longer than " + std::to_string(Interpreter::kMaxSentenceBytes) + " bytes";
  }
  std::size_t word = 0;
  for (char c : s) {
    word = std::isspace(static_cast<unsigned char>(c)) ? 0 : word + 1;
    if (word > Interpreter::kMaxWordBytes) {
      return "a word is longer than " + std::to_string(Interpreter::kMaxWordBytes) + " bytes";
    }
  }
  std::size_t ands = 0;
  for (std::size_t at = s.find(" and "); at != std::string_view::npos; at = s.find(" and ", at + 1)) ++ands;
  if (ands > Interpreter::kMaxConjunctions) {
    return "the sentence joins more than " + std::to_string(Interpreter::kMaxConjunctions) +
           " clauses or names with \"and\"; say it in shorter sentences";
  }
  return {};
}
}  // namespace

Interpretation Interpreter::interpret(std::string_view sentence, bool as_goal) {
  Interpretation result;
  if (std::string why = refusal(sentence); !why.empty()) {
    result.sentence = valid_utf8(sentence) ? std::string(sentence) : std::string("(not UTF-8)");
    result.error = why;
    return result;
  }
  std::map<std::string, Interpretation> memo;
  Interpretation in = interpret_clauses(sentence, as_goal, memo);
  // Never a fact about a name the operator did not write: every name is in
  // the sentence (ignoring case, spaces and the '-' that joins a modifier).
  auto squeeze = [](std::string_view s) {
    std::string out;
    for (char c : s) {
      if (c != ' ' && c != '-') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
  };
  const std::string written = squeeze(sentence);
  for (const Fact& f : in.facts) {
    for (const std::string& name : f.args) {
      if (name == "robot" || written.find(squeeze(name)) != std::string::npos) continue;
      Interpretation refused;
      refused.sentence = std::string(sentence);
      refused.error = "a reading of it names \"" + name + "\", which it does not say";
      return refused;
    }
  }
  return in;
}

// Each part of the sentence between two "and"s is parsed once (memo), so
// splitting stays polynomial in the number of "and"s.
Interpretation Interpreter::interpret_clauses(std::string_view sentence, bool as_goal,
                                              std::map<std::string, Interpretation>& memo) {
  if (auto it = memo.find(std::string(sentence)); it != memo.end()) return it->second;
  Interpretation result = interpret_once(sentence, as_goal, memo);
  memo.emplace(std::string(sentence), result);
  return result;
}

Interpretation Interpreter::interpret_once(std::string_view sentence, bool as_goal,
                                           std::map<std::string, Interpretation>& memo) {
  Interpretation result;
  result.sentence = std::string(sentence);
  std::vector<Linkage> linkages = parser_.parse(sentence);
  std::string why;
  for (const Linkage& l : linkages) {
    if (auto in = explain(l, as_goal, why)) {
      in->sentence = result.sentence;
      return *in;
    }
  }
  // Names written in lower case ("shaft is on base."): Link Grammar wants an
  // article before a common noun, so the words that are not the grammar's
  // own are tried capitalized, as names; the names keep the operator's
  // spelling (the words' text is taken from the sentence as written).
  if (std::string named = capitalize_names(sentence); named != sentence) {
    for (const Linkage& l : parser_.parse(named, 20, sentence)) {
      if (auto in = explain(l, as_goal, why)) {
        in->sentence = result.sentence;
        return *in;
      }
    }
  }
  // A list of names as the subject ("A, B, C, D and E are objects"), which
  // Link Grammar parses only up to a few names: read as pairs that share the
  // rest of the sentence ("A and B are objects", "C and D ...", "D and E ..."),
  // so a list of any length says what each of its names does.
  if (auto pairs = list_as_pairs(sentence); !pairs.empty()) {
    Interpretation all;
    bool ok = true;
    for (const std::string& p : pairs) {
      Interpretation x = interpret_clauses(p, as_goal, memo);
      if (x.kind == SentenceKind::kUnknown || x.kind == SentenceKind::kQuestion ||
          (all.kind != SentenceKind::kUnknown && x.kind != all.kind)) {
        ok = false;
        break;
      }
      all.kind = x.kind;
      for (const Fact& f : x.facts) {
        if (std::find(all.facts.begin(), all.facts.end(), f) == all.facts.end()) all.facts.push_back(f);
      }
    }
    if (ok) {
      all.sentence = result.sentence;
      return all;
    }
  }
  // Two clauses joined by "and": each on its own.
  std::string s(sentence);
  for (std::size_t at = s.find(" and "); at != std::string::npos; at = s.find(" and ", at + 1)) {
    std::string a = s.substr(0, at), b = s.substr(at + 5);
    while (!a.empty() && a.back() == ',') a.pop_back();
    const char end = s.empty() ? '.' : s.back();
    if (a.empty() || b.empty()) continue;
    if (!std::ispunct(static_cast<unsigned char>(a.back()))) a += (end == '?' ? '?' : '.');
    Interpretation x = interpret_clauses(a, as_goal, memo), y = interpret_clauses(b, as_goal, memo);
    if (x.kind != SentenceKind::kUnknown && x.kind == y.kind && x.kind != SentenceKind::kQuestion) {
      x.sentence = result.sentence;
      x.facts.insert(x.facts.end(), y.facts.begin(), y.facts.end());
      return x;
    }
  }
  result.error = linkages.empty() ? "the sentence does not parse"
                                  : (why.empty() ? "it is not a statement, a command or a question I know" : why);
  return result;
}

std::vector<Interpretation> Interpreter::interpret_text(std::string_view text, bool as_goal) {
  std::vector<Interpretation> out;
  for (const std::string& s : split_sentences(text)) out.push_back(interpret(s, as_goal));
  return out;
}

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
  // The question's pattern lives in a frame over the knowledge base, which
  // it leaves unchanged.
  std::shared_ptr<AtomSpace> f = AtomSpace::make_frame(kb);
  AtomSpace& s = *f;
  Handle x = s.add_node(types::kVariableNode, "$x");
  auto on = [&](Handle a, Handle b) { return evaluation(s, "on", {a, b}); };
  switch (q.type) {
    case Question::Type::kWhere: {
      auto below = ask(f, on(concept_node(s, q.args[0]), x), x);
      if (!below.empty()) return q.args[0] + " is on " + list(below) + ".";
      if (ask(f, evaluation(s, "in-hand", {concept_node(s, q.args[0])}), x).size() == 1) {
        return "The robot is holding " + q.args[0] + ".";
      }
      return "I do not know where " + q.args[0] + " is.";
    }
    case Question::Type::kWhatOn: {
      auto above = ask(f, on(x, concept_node(s, q.args[0])), x);
      if (above.empty()) return "Nothing is on " + q.args[0] + ".";
      return list(above) + (above.size() == 1 ? " is on " : " are on ") + q.args[0] + ".";
    }
    case Question::Type::kIsOn: {
      auto below = ask(f, on(concept_node(s, q.args[0]), x), x);
      if (std::find(below.begin(), below.end(), q.args[1]) != below.end()) return "Yes.";
      if (!below.empty()) return "No: " + q.args[0] + " is on " + list(below) + ".";
      return "No.";
    }
    case Question::Type::kHolding: {
      auto held = ask(f, evaluation(s, "in-hand", {x}), x);
      if (held.empty()) return "The robot is holding nothing.";
      return "The robot is holding " + list(held) + ".";
    }
    case Question::Type::kWhichOn: {
      Handle body = s.add_link(types::kAndLink, {s.add_link(types::kInheritanceLink, {x, concept_node(s, q.args[0])}),
                                                 on(x, concept_node(s, q.args[1]))});
      auto which = ask(f, body, x);
      if (which.empty()) return "No " + q.args[0] + " is on " + q.args[1] + ".";
      return list(which) + (which.size() == 1 ? " is on " : " are on ") + q.args[1] + ".";
    }
  }
  return "";
}

std::string question_atomese(const Question& q) {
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
    case Question::Type::kWhichOn:
      return "(Get (And (Inheritance " + x + " " + c(q.args[0]) + ") " + on(x, c(q.args[1])) + "))";
  }
  return "";
}

}  // namespace atomplan::language
