// The closed vocabulary (internal): what a word of the operator's may stand
// for. A reading of a sentence is kept only when each object it names is a
// known object or a name as written, never a function word ("nothing",
// "all"), a word glued onto a name ("Bolt1 next"), an unknown adjective or
// relation taken for a kind ("red", "near"), or a near miss of a known name
// ("SnapRnig1" beside SnapRing1), which is offered instead.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace atomplan::language {

// Words that never name an object (by key: lower case, letters and digits):
// quantifiers, pronouns, demonstratives.
bool is_function_word(std::string_view key);
// Adverbs of manner and politeness ("carefully", "please"): how to act, not
// what; they are set aside with a note.
bool is_manner_word(std::string_view key);
// Adverbs of time that say the state is so now ("currently", "still",
// "already", "now"): set aside without a note.
bool is_time_word(std::string_view key);
// Relations a person may name that the planner does not model ("near",
// "next", "behind", "left").
bool is_unmodelled_relation(std::string_view key);
// The relations and predicates the operator's facts use, as words.
const std::vector<std::string>& relation_words();

// The words of a sentence as written: runs of letters, digits, '-', '_' and
// non-ASCII bytes.
std::vector<std::string> words_of(std::string_view sentence);

// Whether `name` is written in the sentence (its `words`) as a name: one word
// as written; proper-noun words run together ("Blue Tray" -> BlueTray, "Cube 3"
// -> Cube3: each capitalised or a number); or lower-case words joined by '-'
// ("red gear" -> red-gear). On false, `stray` is the word of the sentence that
// the name took in but does not name it ("next" in Bolt1next), if one is found.
bool written_as_name(const std::string& name, const std::vector<std::string>& words, std::string& stray);

// Optimal string alignment distance (insertions, deletions, substitutions and
// transpositions of neighbours).
std::size_t edit_distance(std::string_view a, std::string_view b);
// The known name that `name` is most likely a misspelling of, or empty: the
// letters within 1 edit (2 from 8 letters on) and the digits the same; never
// when the two differ only in their last letter (BoltA, BoltB) or are the
// same name.
std::string misspelling_of(const std::string& name, const std::vector<std::string>& known);
// The relation word that `word` is a misspelling of ("onn" -> "on"), or empty.
std::string relation_misspelling_of(std::string_view word);

}  // namespace atomplan::language
