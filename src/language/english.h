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
// The shapes understood (X, Y objects or surfaces, K a kind), besides the
// everyday forms that normalize() (text_guards.h) rewrites into them:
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
using facts::spoken_name;

enum class SentenceKind { kFact, kGoal, kQuestion, kRetraction, kUnknown };
std::string to_string(SentenceKind k);

struct Question {
  enum class Type { kWhere, kWhatOn, kIsOn, kHolding, kWhichOn, kIsHeld };
  Type type = Type::kWhere;
  // kWhere: X; kWhatOn: Y; kIsOn: X, Y; kWhichOn: K, Y; kIsHeld: X ("Is X in
  // the gripper?", "Is the robot holding X?")
  std::vector<std::string> args;
  // kWhere, kIsOn, kIsHeld about several objects ("Where are A and B?", "Are A and B
  // in the bin?"): the others after args[0].
  std::vector<std::string> also;
};

// A word of the sentence the interpreter would read as another, if the
// operator agrees ("SnapRnig1" as SnapRing1, "onn" as "on").
struct Suggestion {
  std::string word, instead;
  bool name = true;  // a misspelt name (false: a misspelt relation word)
};

struct Normalized;  // text_guards.h

struct Interpretation {
  std::string sentence;
  SentenceKind kind = SentenceKind::kUnknown;
  std::vector<Fact> facts;          // what a fact, goal or retraction says
  std::optional<Question> question;
  std::string error;                // kUnknown: why
  std::optional<Suggestion> suggestion;  // kUnknown: what the operator may have meant
  std::vector<std::string> notes;   // words set aside ("carefully"), forms read as others
  bool correction = false;          // "No, X is on Y": replaces the facts it contradicts
  // A goal of several steps in order ("First put A on B, then put C on A."):
  // how many of `facts` each step holds (empty: one step, no order);
  // `continues`: "Then ..." follows the sentence before it as its next step.
  std::vector<std::size_t> steps;
  bool continues = false;
};

// `text` as the end of a sentence: a full stop added unless it ends with one
// ('.', '?' or '!').
std::string with_full_stop(std::string text);

// Sentences of a text: split after '.', '?' or '!' (and at line ends).
std::vector<std::string> split_sentences(std::string_view text);

class Interpreter {
 public:
  explicit Interpreter(LinkParser& parser) : parser_(parser) {}
  // Names are matched against these (the knowledge base's concept names).
  void set_known_names(std::vector<std::string> names);
  // The kinds "X is a K" may name (by default object and fixed-object).
  void set_known_kinds(std::vector<std::string> kinds);
  // A name the operator confirmed as new although it looks like a known one.
  void accept_new_name(const std::string& name);
  // `as_goal`: declarative sentences state the goal, not facts.
  Interpretation interpret(std::string_view sentence, bool as_goal = false);
  // Limits on what is handed to Link Grammar (longer input is refused with
  // the reason): bytes in a sentence and in a word, and "and"s in a sentence.
  static constexpr std::size_t kMaxSentenceBytes = 2000;
  static constexpr std::size_t kMaxWordBytes = 100;
  static constexpr std::size_t kMaxConjunctions = 12;
  std::vector<Interpretation> interpret_text(std::string_view text, bool as_goal = false);

 private:
  // Why a reading is refused: the first linkage's unexplained word, or a
  // name or kind the vocabulary refuses (which wins: it says more).
  struct Why {
    std::string unexplained, vocabulary;
    std::optional<Suggestion> suggestion;
  };
  Interpretation interpret_clauses(std::string_view sentence, bool as_goal, std::map<std::string, Interpretation>& memo);
  Interpretation ordered(const Interpretation& first, const Normalized& normal, bool as_goal,
                         std::map<std::string, Interpretation>& memo);
  Interpretation interpret_once(std::string_view sentence, bool as_goal, std::map<std::string, Interpretation>& memo);
  std::optional<Interpretation> plural_question(std::string_view sentence, std::map<std::string, Interpretation>& memo);
  std::optional<Interpretation> explain(const Linkage& l, bool as_goal, const std::vector<std::string>& words,
                                        Why& why) const;
  std::string resolve(const std::string& name) const;
  bool known(const std::string& name) const;
  // The closed vocabulary on a reading (vocabulary.h): empty when every name
  // and kind may stand; else why, and perhaps what was meant.
  std::string vocabulary_error(const Interpretation& in, const std::vector<std::string>& words,
                               std::optional<Suggestion>& suggestion) const;
  std::string object_error(const std::string& name, const std::vector<std::string>& words,
                           std::optional<Suggestion>& suggestion) const;
  std::string kind_error(const std::string& kind, const std::vector<std::string>& words,
                         std::optional<Suggestion>& suggestion) const;

  LinkParser& parser_;
  std::vector<std::string> known_;
  std::vector<std::string> kinds_{"object", "fixed-object"};
  std::vector<std::string> accepted_;
};

// Answers a question from the knowledge base with the pattern matcher, in
// English ("SnapRing1 is on SnapRing2.", "Nothing is on BearingSleeve1.").
std::string answer(const Question& q, const std::shared_ptr<atomspace::AtomSpace>& kb);
// The question's pattern in Atomese, for display: a GetLink.
std::string question_atomese(const Question& q);

}  // namespace atomplan::language
