#include "language/text_guards.h"

#include "language/english.h"

#include <algorithm>
#include <cctype>

namespace atomplan::language {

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
}  // namespace atomplan::language
