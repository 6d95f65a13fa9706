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
// Why a sentence is refused before Link Grammar sees it (its tokenizer has
// fixed-size buffers), or empty.
std::string refusal(std::string_view s);

}  // namespace atomplan::language
