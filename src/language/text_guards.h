// What the interpreter does to a sentence before Link Grammar reads it
// (internal): lists of names cut into pairs, lower-case names capitalised,
// and the sentences refused outright (not UTF-8, too long, too many words).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace atomplan::language {

// "A, B, C and D are ...": the pairs "A and B are ...", "C and D are ..." (an
// odd last name goes with the one before it); empty when the sentence does
// not start with a list of three or more one-word names.
std::vector<std::string> list_as_pairs(std::string_view sentence);
// The sentence with each word that starts with a lower-case ASCII letter and
// is none of the words the rules read (verbs, prepositions, articles,
// pronouns, the robot's own nouns) capitalized; of the same length.
std::string capitalize_names(std::string_view sentence);
bool valid_utf8(std::string_view s);

// A sentence in the forms the meaning rules read: words of manner and
// politeness set aside ("Put Gear1 on Gear2 carefully, please."), polite and
// modal commands as plain ones ("Could you put ...?", "I'd like X on Y",
// "I want you to put ..."), wishes about the state as goals ("X should be on
// Y", "The goal is to have X on Y", "Make sure X is on Y").
struct Normalized {
  std::string text;
  bool goal = false;               // a declarative sentence that states the goal
  bool correction = false;         // "No, ...", "Actually, ...": it replaces what it contradicts
  std::vector<std::string> notes;  // what was set aside, for the operator
  // Several steps in order ("First A, then B", "A and then B"): `text` is the
  // first, `then` the others, each normalized; `continues`: the sentence
  // starts with "Then" and follows the one before it.
  std::vector<std::string> then;
  bool continues = false;
};
Normalized normalize(std::string_view sentence);
// Why a sentence is refused before Link Grammar sees it (its tokenizer has
// fixed-size buffers), or empty.
std::string refusal(std::string_view s);

}  // namespace atomplan::language
