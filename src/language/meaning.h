// The meaning rules: from a linkage (linkage_reader.h) to a fact, a goal, a
// correction or a question. Each rule reads the words it explains and
// leaves the rest; the interpreter (english.h) takes a rule's meaning only
// when no word is left.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "language/english.h"
#include "language/linkage_reader.h"

namespace atomplan::language {

struct Meaning {
  SentenceKind kind = SentenceKind::kUnknown;
  std::vector<Fact> facts;
  std::optional<Question> question;
};

// "X is on Y", "X is a K", "X is clear", "the robot is holding X", ...
std::optional<Meaning> declarative(Reader& r, bool as_goal);
// "Put X on Y", "Move X to Y", "Pick up X", "I want X on Y".
std::optional<Meaning> command(Reader& r);
// "Where is X?", "What is on X?", "Is X on Y?", "What is the robot holding?", "Which Ks are in Y?".
std::optional<Meaning> question(Reader& r);

}  // namespace atomplan::language
