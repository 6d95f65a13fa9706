#include "language/english.h"

#include <map>
#include <regex>

#include <algorithm>
#include <cctype>
#include <initializer_list>

#include "atomese/reader.h"
#include "atomese/writer.h"
#include "query/executor.h"
#include "query/matcher.h"
#include "query/pattern.h"

#include "language/meaning.h"
#include "language/text_guards.h"
#include "language/vocabulary.h"

namespace atomplan::language {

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

std::string with_full_stop(std::string text) {
  if (text.empty() || (text.back() != '.' && text.back() != '?' && text.back() != '!')) text += '.';
  return text;
}

void Interpreter::set_known_names(std::vector<std::string> names) { known_ = std::move(names); }
void Interpreter::set_known_kinds(std::vector<std::string> kinds) { kinds_ = std::move(kinds); }
void Interpreter::accept_new_name(const std::string& name) { accepted_.push_back(name); }

std::string Interpreter::resolve(const std::string& name) const {
  const std::string k = key(name);
  for (const std::string& n : known_) {
    if (key(n) == k) return n;
  }
  return name;
}

bool Interpreter::known(const std::string& name) const {
  const std::string k = key(name);
  return std::any_of(known_.begin(), known_.end(), [&](const std::string& n) { return key(n) == k; });
}

namespace {

std::string quoted(const std::string& w) { return "'" + w + "'"; }

std::string listing(const std::vector<std::string>& xs) {
  std::string s;
  for (std::size_t i = 0; i < xs.size(); ++i) s += (i == 0 ? "" : i + 1 == xs.size() ? " and " : ", ") + xs[i];
  return s;
}

// Why a word that a reading took for part of a name or a kind cannot be one.
std::string stray_word_error(const std::string& word, std::optional<Suggestion>& suggestion) {
  const std::string k = key(word);
  if (is_unmodelled_relation(k)) {
    return quoted(word) + " is not a relation I plan with; I know on, in, on top of and under";
  }
  if (std::string r = relation_misspelling_of(word); !r.empty()) {
    suggestion = Suggestion{word, r, false};
    return quoted(word) + " is not a word I know. Did you mean " + quoted(r) + "?";
  }
  return "";
}

// The empty forms: "Nothing is on X" says X is clear, "The robot is holding
// nothing" that the hand is free.
void read_empty_forms(Interpretation& in) {
  for (Fact& f : in.facts) {
    // "X is (not) in the gripper": the robot holds it (or not).
    if (f.predicate == "on" && is_robot(f.args[1])) f = Fact{"in-hand", {f.args[0]}};
    if (in.kind == SentenceKind::kRetraction) continue;
    if (f.predicate == "on" && key(f.args[0]) == "nothing") f = Fact{"clear", {f.args[1]}};
    if (f.predicate == "in-hand" && key(f.args[0]) == "nothing") f = Fact{"hand-free", {}};
  }
}

// A noun phrase with a quantifier or a number ("all disks", "two cubes",
// "every gear") is not one object's name.
bool quantified(const std::string& name, const std::vector<std::string>& words) {
  static const std::vector<std::string> kQuantifiers = {"all", "every", "each", "any", "some", "both", "several",
                                                        "many", "few", "two", "three", "four", "five", "most"};
  const std::string head = key(name.substr(name.rfind('-') == std::string::npos ? 0 : name.rfind('-') + 1));
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (key(words[i]) != head) continue;
    for (std::size_t j = i; j-- > 0 && i - j <= 3;) {
      const std::string w = lower(words[j]);
      if (std::find(kQuantifiers.begin(), kQuantifiers.end(), w) != kQuantifiers.end()) return true;
      if (one_of(w, {"the", "a", "an", "on", "in", "is", "are", "put", "move", "place", "stack"})) break;
    }
  }
  return false;
}

}  // namespace

std::string Interpreter::kind_error(const std::string& kind, const std::vector<std::string>& words,
                                    std::optional<Suggestion>& suggestion) const {
  const std::string k = key(kind);
  for (const std::string& known_kind : kinds_) {
    if (key(known_kind) == k || key(known_kind) + "s" == k) return "";
  }
  // The word of the sentence that made the kind: its first part, or the
  // first word glued onto it.
  std::string stray;
  if (!written_as_name(kind, words, stray) && !stray.empty()) {
    if (std::string why = stray_word_error(stray, suggestion); !why.empty()) return why;
  }
  const std::string first = kind.substr(0, kind.find('-'));
  if (std::string why = stray_word_error(first, suggestion); !why.empty()) return why;
  return quoted(stray.empty() ? kind : stray) + " is not a kind I know (I know " + listing(kinds_) +
         "); I can tell where things are (on, in, on top of, under), what the robot holds and what is clear";
}

std::string Interpreter::object_error(const std::string& name, const std::vector<std::string>& words,
                                      std::optional<Suggestion>& suggestion) const {
  if (is_robot(name)) return "";
  const std::string k = key(name);
  for (const std::string& kind : kinds_) {
    if (key(kind) == k || key(kind) + "s" == k) {
      return quoted(name) + " is a kind, not an object: name the objects one by one (Cube1, Cube2 ...)";
    }
  }
  std::string part;
  for (std::size_t at = 0; at <= name.size(); ++at) {
    if (at == name.size() || name[at] == '-') {
      if (is_function_word(key(part))) {
        return quoted(part) + " does not name an object: say which one (Cube1, the red gear ...)";
      }
      part.clear();
    } else {
      part += name[at];
    }
  }
  if (known(name)) return "";
  if (quantified(name, words)) {
    return "\"" + name + "\" is several objects or none in particular: name each one (Cube1, Cube2 ...)";
  }
  std::string stray;
  if (!written_as_name(name, words, stray)) {
    if (!stray.empty()) {
      if (std::string why = stray_word_error(stray, suggestion); !why.empty()) return why;
      return quoted(stray) + " is not part of a name I can read in \"" + name + "\"";
    }
    return "I cannot find the name \"" + name + "\" as written";
  }
  if (std::find(accepted_.begin(), accepted_.end(), name) != accepted_.end()) return "";
  std::vector<std::string> objects;
  for (const std::string& n : known_) {
    const bool kind = std::any_of(kinds_.begin(), kinds_.end(), [&](const std::string& x) { return key(x) == key(n); });
    if (!kind && !is_robot(n)) objects.push_back(n);
  }
  if (std::string meant = misspelling_of(name, objects); !meant.empty()) {
    suggestion = Suggestion{name, meant, true};
    return name + " is new to me. Did you mean " + meant + "?";
  }
  return "";
}

std::string Interpreter::vocabulary_error(const Interpretation& in, const std::vector<std::string>& words,
                                          std::optional<Suggestion>& suggestion) const {
  for (const Fact& f : in.facts) {
    for (std::size_t i = 0; i < f.args.size(); ++i) {
      const bool kind = f.predicate == "is-a" && i == 1;
      std::string why = kind ? kind_error(f.args[i], words, suggestion) : object_error(f.args[i], words, suggestion);
      if (!why.empty()) return why;
    }
  }
  if (in.question) {
    for (std::size_t i = 0; i < in.question->args.size(); ++i) {
      const bool kind = in.question->type == Question::Type::kWhichOn && i == 0;
      const std::string& a = in.question->args[i];
      std::string why = kind ? kind_error(a, words, suggestion) : object_error(a, words, suggestion);
      if (!why.empty()) return why;
    }
  }
  return "";
}

std::optional<Interpretation> Interpreter::explain(const Linkage& l, bool as_goal, const std::vector<std::string>& words,
                                                   Why& why) const {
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
      if (why.unexplained.empty()) why.unexplained = "the word '" + left + "' is not part of anything I understand";
      continue;
    }
    Interpretation in;
    in.kind = m->kind;
    in.facts = m->facts;
    in.question = m->question;
    read_empty_forms(in);
    std::optional<Suggestion> suggestion;
    if (std::string bad = vocabulary_error(in, words, suggestion); !bad.empty()) {
      if (why.vocabulary.empty()) why.vocabulary = bad, why.suggestion = suggestion;
      continue;
    }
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

Interpretation Interpreter::interpret(std::string_view sentence, bool as_goal) {
  Interpretation result;
  if (std::string why = refusal(sentence); !why.empty()) {
    result.sentence = valid_utf8(sentence) ? std::string(sentence) : std::string("(not UTF-8)");
    result.error = why;
    return result;
  }
  std::map<std::string, Interpretation> memo;
  if (auto q = plural_question(sentence, memo)) {
    q->sentence = std::string(sentence);
    return *q;
  }
  const Normalized normal = normalize(sentence);
  Interpretation in = normal.text.empty() ? Interpretation{}
                                          : interpret_clauses(normal.text, as_goal || normal.goal, memo);
  if (normal.text.empty()) in.error = "it says nothing I can act on";
  if (!normal.then.empty() && in.kind != SentenceKind::kUnknown) in = ordered(in, normal, as_goal, memo);
  in.continues = normal.continues && in.kind == SentenceKind::kGoal;
  in.sentence = std::string(sentence);
  in.notes.insert(in.notes.begin(), normal.notes.begin(), normal.notes.end());
  in.correction = normal.correction && in.kind == SentenceKind::kFact;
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

// "Where are A and B?", "Are A, B and C in the red bin?": the question
// about each object, asked as one; nullopt for any other sentence.
std::optional<Interpretation> Interpreter::plural_question(std::string_view sentence,
                                                           std::map<std::string, Interpretation>& memo) {
  auto re = [](const char* p) { return std::regex(p, std::regex::ECMAScript | std::regex::icase | std::regex::optimize); };
  static const std::regex kWhere = re(R"(^\s*where are (.+?)\s*\?\s*$)");
  static const std::regex kAre = re(R"(^\s*are (.+?) (on top of|on|in|inside) (.+?)\s*\?\s*$)");
  static const std::regex kSeparator = re(R"(\s*,\s*(?:and\s+)?|\s+and\s+)");
  const std::string s(sentence);
  std::smatch m;
  const bool where = std::regex_match(s, m, kWhere);
  if (!where && !std::regex_match(s, m, kAre)) return std::nullopt;
  std::vector<std::string> names;
  const std::string list = m[1].str();
  for (std::sregex_token_iterator it(list.begin(), list.end(), kSeparator, -1), end; it != end; ++it) {
    if (!it->str().empty()) names.push_back(it->str());
  }
  if (names.size() < 2) return std::nullopt;
  Interpretation all;
  for (const std::string& n : names) {
    const std::string one = where ? "Where is " + n + "?" : "Is " + n + " " + m[2].str() + " " + m[3].str() + "?";
    Interpretation in = interpret_clauses(one, false, memo);
    if (in.kind == SentenceKind::kUnknown) return in;
    // Each object's question of one kind: where, on the same Y, or held.
    using T = Question::Type;
    const bool asked = in.kind == SentenceKind::kQuestion && in.question;
    const T type = asked ? in.question->type : T::kWhatOn;
    bool fits = asked && (where ? type == T::kWhere : type == T::kIsOn || type == T::kIsHeld);
    if (fits && all.question) {
      fits = type == all.question->type && (type != T::kIsOn || in.question->args[1] == all.question->args[1]);
    }
    if (!fits) {
      Interpretation refused;
      refused.error = "I can answer it about one object at a time: \"" + one + "\" is not a question I know";
      return refused;
    }
    if (!all.question) {
      all = in;
    } else {
      all.question->also.push_back(in.question->args[0]);
      all.notes.insert(all.notes.end(), in.notes.begin(), in.notes.end());
    }
  }
  return all;
}

// The steps of an ordered request, each a goal, in one interpretation.
Interpretation Interpreter::ordered(const Interpretation& first, const Normalized& normal, bool as_goal,
                                    std::map<std::string, Interpretation>& memo) {
  Interpretation in = first;
  in.steps = {in.facts.size()};
  for (std::size_t i = 0; i <= normal.then.size(); ++i) {
    const Interpretation step = i == 0 ? first : interpret_clauses(normal.then[i - 1], as_goal || normal.goal, memo);
    if (step.kind == SentenceKind::kUnknown) return step;
    if (step.kind != SentenceKind::kGoal) {
      Interpretation refused;
      refused.error = "step " + std::to_string(i + 1) + " (\"" + (i == 0 ? normal.text : normal.then[i - 1]) +
                      "\") is not something to do; in a request of several steps each one says what to do";
      return refused;
    }
    if (i == 0) continue;
    in.facts.insert(in.facts.end(), step.facts.begin(), step.facts.end());
    in.notes.insert(in.notes.end(), step.notes.begin(), step.notes.end());
    in.steps.push_back(step.facts.size());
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
  const std::vector<std::string> words = words_of(sentence);
  Why why;
  for (const Linkage& l : linkages) {
    if (auto in = explain(l, as_goal, words, why)) {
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
      if (auto in = explain(l, as_goal, words, why)) {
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
  if (!why.vocabulary.empty()) {
    result.error = why.vocabulary;
    result.suggestion = why.suggestion;
    return result;
  }
  // No reading: a relation the planner does not model says why, or a
  // misspelt relation word where one belongs (after "is").
  for (const std::string& w : words) {
    if (is_unmodelled_relation(key(w))) {
      result.error = quoted(w) + " is not a relation I plan with; I know on, in, on top of and under";
      return result;
    }
  }
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (!one_of(lower(words[i - 1]), {"is", "are", "was", "were"})) continue;
    std::optional<Suggestion> suggestion;
    if (std::string bad = stray_word_error(words[i], suggestion); !bad.empty()) {
      result.error = bad;
      result.suggestion = suggestion;
      return result;
    }
  }
  // A goal that something must not hold ("Don't put X on Y", "X must not be
  // on Y"): the planner's goals say what must hold.
  {
    static const std::regex kNegativeGoal(
        R"(^\s*(?:please,? )?(?:(?:do not|don't|never|stop|avoid) |(?:could|can|would|will) you not |i (?:do not|don't) want |.+ (?:should|must|need|needs|has|have|ought) ?(?:not|n't) (?:to )?(?:be|go) ).*$)",
        std::regex::ECMAScript | std::regex::icase);
    if (std::regex_match(result.sentence, kNegativeGoal)) {
      result.error = "I plan for what must hold, not for what must not: say where it should be instead";
      return result;
    }
  }
  // "X is ADJ": a property the planner does not know.
  if (words.size() >= 3 && one_of(lower(words[words.size() - 2]), {"is", "are"}) &&
      std::none_of(words.begin(), words.end(), [](const std::string& w) { return one_of(lower(w), {"not", "what", "where", "which", "who"}); })) {
    result.error = quoted(words.back()) + " is not something I know of an object; I can tell where things are (on, in, " +
                   "on top of, under), what the robot holds and what is clear";
    return result;
  }
  result.error = linkages.empty() ? "the sentence does not parse"
                                  : (why.unexplained.empty() ? "it is not a statement, a command or a question I know"
                                                             : why.unexplained);
  return result;
}

std::vector<Interpretation> Interpreter::interpret_text(std::string_view text, bool as_goal) {
  std::vector<Interpretation> out;
  for (const std::string& s : split_sentences(text)) out.push_back(interpret(s, as_goal));
  return out;
}

}  // namespace atomplan::language
