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

#include "language/meaning.h"
#include "language/text_guards.h"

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

}  // namespace atomplan::language
