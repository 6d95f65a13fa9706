// The operator's English: sentences to facts, goals, questions and
// corrections, as OpenCog's RelEx2Logic does on top of Link Grammar, with
// atomplan's own rules from links to meaning.
//
// Text is split into sentences; each is parsed, and its linkages are tried
// in cost order: the first that a rule explains completely (every word but
// determiners and punctuation used) gives the meaning. A sentence of two
// clauses joined by "and" is also tried as two sentences. Names keep their
// spelling (taken from the text, not the dictionary) and are matched to the
// names the knowledge base knows, ignoring case, spaces and hyphens ("the
// blue bin" is BlueBin when BlueBin is known); articles are dropped.
//
// The shapes understood (X, Y objects or surfaces, K a kind):
//   X is on / in / on top of Y, Y is under X          on(X, Y)
//   X is a K, X, Y and Z are Ks                        is-a(X, K)
//   The robot is holding X, The robot holds X          in-hand(X)
//   The gripper (hand, robot) is empty / free           hand-free
//   X is clear                                          clear(X)
//   X and Y are on Z; one clause and another            one fact per name / clause
//   X is not on Y (a correction)                        retraction of on(X, Y)
//   Put / Stack / Place X on Y, Move X (from A) to Y,
//   I want X on Y                                       goal on(X, Y)
//   Pick up X                                           goal in-hand(X)
//   Where is X? What is on X? Is X on Y?
//   What is the robot holding? Which Ks are in Y?       questions
// Declarative sentences are goals when the caller says so (a goal file).
#pragma once

#include <optional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "atomspace/atomspace.h"
#include "facts/fact.h"
#include "language/link_parser.h"
#include "planner/task/task.h"

namespace atomplan::language {

// The operator's facts (facts/fact.h).
using facts::Fact;
using facts::FactFile;
using facts::atom_fact;
using facts::fact_atom;
using facts::fact_task;
using facts::read_fact_file;

enum class SentenceKind { kFact, kGoal, kQuestion, kRetraction, kUnknown };
std::string to_string(SentenceKind k);

struct Question {
  enum class Type { kWhere, kWhatOn, kIsOn, kHolding, kWhichOn };
  Type type = Type::kWhere;
  std::vector<std::string> args;  // kWhere: X; kWhatOn: Y; kIsOn: X, Y; kWhichOn: K, Y
};

struct Interpretation {
  std::string sentence;
  SentenceKind kind = SentenceKind::kUnknown;
  std::vector<Fact> facts;          // what a fact, goal or retraction says
  std::optional<Question> question;
  std::string error;                // kUnknown: why
};

// Sentences of a text: split after '.', '?' or '!' (and at line ends).
std::vector<std::string> split_sentences(std::string_view text);

class Interpreter {
 public:
  explicit Interpreter(LinkParser& parser) : parser_(parser) {}
  // Names are matched against these (the knowledge base's concept names).
  void set_known_names(std::vector<std::string> names);
  // `as_goal`: declarative sentences state the goal, not facts.
  Interpretation interpret(std::string_view sentence, bool as_goal = false);
  // Limits on what is handed to Link Grammar (longer input is refused with
  // the reason): bytes in a sentence and in a word, and "and"s in a sentence.
  static constexpr std::size_t kMaxSentenceBytes = 2000;
  static constexpr std::size_t kMaxWordBytes = 100;
  static constexpr std::size_t kMaxConjunctions = 12;
  std::vector<Interpretation> interpret_text(std::string_view text, bool as_goal = false);

 private:
  Interpretation interpret_clauses(std::string_view sentence, bool as_goal, std::map<std::string, Interpretation>& memo);
  Interpretation interpret_once(std::string_view sentence, bool as_goal, std::map<std::string, Interpretation>& memo);
  std::optional<Interpretation> explain(const Linkage& l, bool as_goal, std::string& why) const;
  std::string resolve(const std::string& name) const;

  LinkParser& parser_;
  std::vector<std::string> known_;
};

// Answers a question from the knowledge base with the pattern matcher, in
// English ("SnapRing1 is on SnapRing2.", "Nothing is on BearingSleeve1.").
std::string answer(const Question& q, const std::shared_ptr<atomspace::AtomSpace>& kb);
// The question's pattern in Atomese, for display: a GetLink.
std::string question_atomese(const Question& q);

}  // namespace atomplan::language
