// The operator's sentences as a table (tests/data/english/operator_sentences.tsv):
// each row a context (which objects the robot knows), a sentence and what it
// must mean — facts, a goal, a correction or a question, or a refusal with
// the reason (and what was meant, for a misspelling). Every row must be
// right; a refusal must never come with facts.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "language/english.h"
#include "language/link_parser.h"

namespace atomplan::language {
namespace {

LinkParser& parser() {
  static std::unique_ptr<LinkParser> p = [] {
    auto r = LinkParser::open();
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? std::move(r.value()) : nullptr;
  }();
  return *p;
}

// The contexts a row may name: the objects and surfaces the robot knows.
const std::map<std::string, std::vector<std::string>>& contexts() {
  static const std::map<std::string, std::vector<std::string>> kContexts = {
      {"-", {"object", "fixed-object", "robot", "workbench"}},
      {"cell",
       {"object", "fixed-object", "robot", "workbench", "table", "SnapRing1", "SnapRing2", "BearingSleeve1",
        "BearingSleeve2", "RecirculatingBallSleeve", "RedBin", "BlueBin", "GreenBin", "BlueTray", "Gear1", "Gear2",
        "Bolt1", "Bolt2", "Cube1", "Cube2", "PCB1", "PCB2", "PCB3", "Washer1", "Washer2", "Cup1", "Cup2"}},
  };
  return kContexts;
}

std::string question_text(const Question& q) {
  static const char* const kNames[] = {"where", "what-on", "is-on", "holding", "which-on", "is-held"};
  std::string s = kNames[static_cast<int>(q.type)] + std::string("(");
  for (std::size_t i = 0; i < q.args.size(); ++i) s += (i ? ", " : "") + q.args[i];
  s += ")";
  for (const std::string& x : q.also) {  // "Are A and B on C?": is-on(A, C) & is-on(B, C)
    std::vector<std::string> args = q.args;
    args[0] = x;
    s += " & " + question_text(Question{q.type, args, {}});
  }
  return s;
}

// What an interpretation says, in the table's notation.
std::string described(const Interpretation& in) {
  if (in.kind == SentenceKind::kUnknown) {
    return in.suggestion ? "meant: " + in.suggestion->instead : "refused";
  }
  std::string s = to_string(in.kind);
  if (in.question) return s + " " + question_text(*in.question);
  // An ordered goal: " then " between its steps; "then" first when the
  // sentence follows the one before it ("Then put ...").
  std::vector<std::size_t> starts;
  for (std::size_t i = 0, at = 0; i < in.steps.size(); at += in.steps[i++]) {
    if (i > 0) starts.push_back(at);
  }
  if (in.continues) s += " then";
  for (std::size_t i = 0; i < in.facts.size(); ++i) {
    const bool later = std::find(starts.begin(), starts.end(), i) != starts.end();
    s += (i == 0 ? " " : later ? " then " : " | ") + in.facts[i].to_string();
  }
  return s;
}

struct Row {
  int line = 0;
  std::string context, sentence, want;
};

std::vector<Row> rows() {
  std::ifstream in(std::string(ATOMPLAN_SOURCE_DIR) + "/tests/data/english/operator_sentences.tsv");
  std::vector<Row> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Row r;
    r.line = n;
    std::getline(fields, r.context, '\t');
    std::getline(fields, r.sentence, '\t');
    std::getline(fields, r.want, '\t');
    out.push_back(r);
  }
  return out;
}

TEST(OperatorSentences, EveryRowMeansWhatItSays) {
  const std::vector<Row> table = rows();
  ASSERT_GE(table.size(), 300u) << "the table is read from tests/data/english/operator_sentences.tsv";
  int refusals = 0, right = 0;
  for (const Row& r : table) {
    ASSERT_TRUE(contexts().contains(r.context)) << "line " << r.line << ": no context " << r.context;
    Interpreter interpreter(parser());
    interpreter.set_known_names(contexts().at(r.context));
    const Interpretation in = interpreter.interpret(r.sentence);
    // "refused: WORDS": refused, the reason holding WORDS.
    const bool want_refusal = r.want.rfind("refused", 0) == 0;
    std::string got = described(in);
    bool ok = false;
    if (want_refusal) {
      ++refusals;
      const std::string words = r.want.size() > 9 ? r.want.substr(9) : "";
      ok = got == "refused" && in.error.find(words) != std::string::npos;
      if (!ok && got == "refused") got += ": " + in.error;
    } else {
      ok = got == r.want;
      if (!ok && in.kind == SentenceKind::kUnknown) got += ": " + in.error;
    }
    EXPECT_TRUE(ok) << "line " << r.line << ": \"" << r.sentence << "\"\n  wanted: " << r.want << "\n  got:    " << got;
    if (in.kind == SentenceKind::kUnknown) {
      EXPECT_TRUE(in.facts.empty()) << "line " << r.line << ": a refusal with facts";
    }
    right += ok;
  }
  EXPECT_GE(refusals, 60) << "rows that must be refused";
  std::cout << right << " of " << table.size() << " rows right (" << refusals << " refusals)\n";
}

}  // namespace
}  // namespace atomplan::language
