#include "language/text_guards.h"

#include "language/english.h"
#include "language/vocabulary.h"
#include "language/words.h"

#include <algorithm>
#include <cctype>
#include <regex>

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

namespace {

// `s` starts with `prefix`, ignoring case.
bool starts_with_nocase(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[i])) != std::tolower(static_cast<unsigned char>(prefix[i]))) return false;
  }
  return true;
}

std::string trimmed(std::string s) {
  std::size_t a = s.find_first_not_of(" \t,");
  if (a == std::string::npos) return {};
  std::size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

// The sentence without the words of manner, politeness and time
// (vocabulary.h), and the commas and "and"s they leave ("quickly and
// carefully"); `notes` says which were set aside.
std::string without_manner(std::string_view sentence, std::vector<std::string>& notes) {
  static const std::regex kTimePhrases(R"(,?\s*\b(?:right now|at the moment|at present|for now|just now)\b)",
                                       std::regex::ECMAScript | std::regex::icase);
  const std::string plain = std::regex_replace(std::string(sentence), kTimePhrases, "");
  sentence = plain;
  std::string out;
  std::size_t removed_at = std::string::npos;  // where out ended after the last word set aside
  std::size_t i = 0;
  while (i < sentence.size()) {
    std::size_t j = i;
    while (j < sentence.size() && (std::isalnum(static_cast<unsigned char>(sentence[j])) || sentence[j] == '-')) ++j;
    if (j == i) {
      out += sentence[i++];
      continue;
    }
    const std::string word(sentence.substr(i, j - i));
    if (is_manner_word(key(word)) || is_time_word(key(word))) {
      if (is_manner_word(key(word)) && key(word) != "please") {
        notes.push_back("I take '" + word + "' as how to do it; the plan is the same");
      }
      while (!out.empty() && (out.back() == ' ' || out.back() == ',')) out.pop_back();
      // "quickly and carefully": the "and" between two words set aside goes too.
      for (std::string_view joint : {" and", " or"}) {
        if (removed_at != std::string::npos && out.size() == removed_at + joint.size() && out.ends_with(joint)) {
          out.resize(removed_at);
        }
      }
      removed_at = out.size();
      while (j < sentence.size() && sentence[j] == ',') ++j;
      if (!out.empty() && j < sentence.size() && std::isalnum(static_cast<unsigned char>(sentence[j]))) out += ' ';
      i = j;
      continue;
    }
    out += word;
    i = j;
  }
  return trimmed(out);
}

}  // namespace

namespace {

// A rewrite of an everyday form into one the rules read: a pattern (matched
// on the whole sentence, ignoring case), what it becomes, and what the form
// says beyond its words.
struct Rewrite {
  std::regex pattern;
  std::string into;
  enum Says { kSame, kGoal, kCorrection } says = kSame;
};

const std::vector<Rewrite>& rewrites() {
  using R = Rewrite;
  auto re = [](const char* p) { return std::regex(p, std::regex::ECMAScript | std::regex::icase | std::regex::optimize); };
  // The subject and objects: anything but the sentence's end.
  static const std::vector<Rewrite> kRewrites = {
      // Corrections with a lead-in: "No, X is on Y", "Actually, ...".
      R{re(R"(^(?:no|actually|correction|sorry|wait|oops|in fact)\s*[,:;]?\s+(.+)$)"), "$1", R::kCorrection},
      R{re(R"(^(.+?) isn't (.+)$)"), "$1 is not $2"},
      R{re(R"(^(.+?) aren't (.+)$)"), "$1 are not $2"},
      R{re(R"(^(.+?) (is|are) no longer (.+)$)"), "$1 $2 not $3"},
      // The hand: "the robot's hand" is the gripper.
      R{re(R"(^(?:the )?(?:robot's|robots|robot) (?:hand|gripper) (.+)$)"), "The gripper $1"},
      R{re(R"(^(.+?) (?:the )?(?:robot's|robots|the robot) (?:hand|gripper)(.*)$)"), "$1 the gripper$2"},
      R{re(R"(^(?:nobody|no one|nothing) is (?:holding|carrying) (.+?)([.!]?)$)"), "The robot is not holding $1$2"},
      R{re(R"(^(?:is|are) (?:the )?(?:robot|gripper|hand) (?:holding|carrying|gripping|grasping) (.+?)\?$)"),
        "Is $1 in the gripper?"},
      R{re(R"(^(?:does|do) (?:the )?(?:robot|gripper|hand) (?:hold|have|carry) (.+?)\?$)"), "Is $1 in the gripper?"},
      R{re(R"(^(is|are) (.+?) (?:held|carried|grasped|gripped|in hand)(?: by the (?:robot|gripper|hand))?\?$)"),
        "$1 $2 in the gripper?"},
      R{re(R"(^what does (?:the )?(?:robot|gripper|hand) (?:hold|have|carry)\?$)"), "What is the robot holding?"},
      R{re(R"(^(?:the )?(?:robot|gripper|hand) (?:holds|is holding|has|carries|is carrying) nothing([.!]?)$)"),
        "The gripper is empty$1"},
      R{re(R"(^(?:the )?(?:robot|gripper|hand) (?:is not|isn't|does not|doesn't) (?:holding|hold|have|carrying|carry) anything([.!]?)$)"),
        "The gripper is empty$1"},
      R{re(R"(^nothing is (?:in|held by) the (?:robot|gripper|hand)([.!]?)$)"), "The gripper is empty$1"},
      R{re(R"(^(.+?) (is|are) (?:held|carried|grasped|gripped) by the (?:robot|gripper|hand)([.!]?)$)"),
        "The robot is holding $1$3"},
      // Support in other words.
      R{re(R"(^(.+?) (?:sits|rests|lies|stands|sit|rest|lie|stand|is sitting|is resting|is lying|is standing|are sitting|are resting|are lying|are standing) (on top of|on|in|inside|under|onto) (.+)$)"),
        "$1 is $2 $3"},
      // Where something was put is where it is; where it is to be put, the goal.
      R{re(R"(^(.+?) (?:was|has been|had been|is|gets|got|is now|was just) (?:put|placed|set|stacked|laid|dropped|moved|left|kept|stored|located|positioned|seated|mounted) (?:down )?(on top of|onto|on|into|in|inside|under|beneath|underneath|below) (.+)$)"),
        "$1 is $2 $3"},
      R{re(R"(^(.+?) (?:were|have been|had been|are|get|are now) (?:put|placed|set|stacked|laid|dropped|moved|left|kept|stored|located|positioned|seated|mounted) (?:down )?(on top of|onto|on|into|in|inside|under|beneath|underneath|below) (.+)$)"),
        "$1 are $2 $3"},
      R{re(R"(^(.+?) (should|must|ought to|has to|have to|needs to|need to|is to|are to) (?:be|go|get) (?:put|placed|set|stacked|laid|moved|positioned|seated|mounted) (?:down )?(on top of|onto|on|into|in|inside|under) (.+)$)"),
        "$1 $2 be $3 $4"},
      R{re(R"(^(.+?) (?:is|are) (?:at|on) the top of (.+)$)"), "$1 is on top of $2"},
      R{re(R"(^(.+?) (?:supports|holds up|carries) ((?!nothing)[^ .!?]+(?: [^ .!?]+){0,2})([.!]?)$)"), "$2 is on $1$3"},
      R{re(R"(^there is nothing (on|in|on top of) (.+)$)"), "Nothing is $1 $2"},
      R{re(R"(^(.+?) (?:has|holds|contains) nothing(?: on (?:it|top))?([.!]?)$)"), "Nothing is on $1$2"},
      R{re(R"(^(?:there is|there's) (.+?) (on|in|on top of) (.+)$)"), "$1 is $2 $3"},
      // Questions in other words.
      R{re(R"(^(?:can|could) you tell me where (.+?) is\??$)"), "Where is $1?"},
      R{re(R"(^(?:do you know|tell me) where (.+?) is[.?]?$)"), "Where is $1?"},
      R{re(R"(^what is (?!on\b|under\b|the robot\b|in\b)(.+?) (?:on|in|sitting on|lying on)\?$)"), "Where is $1?"},
      R{re(R"(^what is under (.+?)\?$)"), "Where is $1?"},
      R{re(R"(^is (?:the )?(?:gripper|hand|robot) (?:empty|free)\?$)"), "What is the robot holding?"},
      R{re(R"(^is there (?:anything|something) (on|in|on top of) (.+?)\?$)"), "What is $1 $2?"},
      R{re(R"(^is (.+?) clear\?$)"), "What is on $1?"},
      R{re(R"(^(?:is|are) (?:anything|something) (on|in|on top of) (.+?)\?$)"), "What is $1 $2?"},
      // Commands in other words.
      R{re(R"(^(?:take|bring|carry|return|send|deliver) (.+?) (?:over |back )?(?:to|onto) (.+)$)"), "Put $1 on $2"},
      R{re(R"(^(?:put|set|place|lay) down (.+?) (on|onto|in|into) (.+)$)"), "Put $1 $2 $3"},
      R{re(R"(^(?:put|set|place|lay) (.+?) down (on|onto|in|into) (.+)$)"), "Put $1 $2 $3"},
      R{re(R"(^(?:drop|release|deposit|transfer|lower|insert|load|return) (.+?) (?:in|into|inside) (.+)$)"), "Put $1 in $2"},
      R{re(R"(^(?:drop|release|deposit|transfer|lower|return) (.+?) (on top of|onto|on) (.+)$)"), "Put $1 $2 $3"},
      R{re(R"(^unstack (.+?) from (.+?)([.!]?)$)"), "Pick up $1$3"},
      R{re(R"(^(?:take|lift|pick|grab|get|remove) (.+?) (?:off|from|out of) (.+?)([.!]?)$)"), "Pick up $1$3"},
      R{re(R"(^(?:grab|take|lift|grasp|get|seize|hold) (.+?)(?: up)?([.!]?)$)"), "Pick up $1$2"},
      R{re(R"(^clear (.+?)([.!]?)$)"), "$1 is clear$2", R::kGoal},
      R{re(R"(^(?:empty|free) the (?:gripper|hand)([.!]?)$)"), "The gripper is empty$1", R::kGoal},
      // The verb left out after "and": "Stack A on B and B on C."
      R{re(R"(^(put|stack|place|set|move|lay) (.+?) (on top of|onto|on|into|in) (.+?),? and (?!then\b)(?!put\b|stack\b|place\b|set\b|move\b|lay\b)(.+?) (on top of|onto|on|into|in) (.+)$)"),
        "$1 $2 $3 $4 and $1 $5 $6 $7"},
  };
  return kRewrites;
}

// "Cube 3" as the name Cube3: a capitalised word and the number after it.
std::string joined_numbers(std::string s) {
  static const std::regex kSpaced(R"(\b([A-Z][A-Za-z]*) ([0-9]+)\b)");
  return std::regex_replace(s, kSpaced, "$1$2");
}

}  // namespace

namespace {

// Several steps in order: "First A, then B", "A and then B", "A, then B"
// (the parts), or "Then B" (`continues`: it follows the sentence before).
struct Steps {
  std::vector<std::string> parts;
  bool continues = false;
};

Steps ordered_steps(std::string_view sentence) {
  auto re = [](const char* p) { return std::regex(p, std::regex::ECMAScript | std::regex::icase | std::regex::optimize); };
  static const std::regex kFirstThen = re(R"(^\s*first,? (.+?),? (?:and )?then,? (.+)$)");
  static const std::regex kAndThen = re(R"(^(.+?)(?:,? and then|, then|; then),? (.+)$)");
  static const std::regex kLeading = re(R"(^\s*(?:and )?(?:then|next|after that|afterwards|finally),? (.+)$)");
  static const std::regex kCommand = re(R"(^\s*(put|stack|place|set|move|lay) .+ (?:on top of|onto|on|into|in) .+$)");
  static const std::regex kBare = re(R"(^(?!(?:put|stack|place|set|move|lay|pick|take|grab|lift|unstack|clear|empty)\b)(?:(?!\b(?:is|are)\b).)+ (?:on top of|onto|on|into|in) .+$)");
  Steps st;
  std::smatch m;
  const std::string s(sentence);
  if (std::regex_match(s, m, kFirstThen) || std::regex_match(s, m, kAndThen)) {
    st.parts = {trimmed(m[1].str()), trimmed(m[2].str())};
    // "Put A on B and then C on A": the second step's verb is the first's.
    std::smatch verb;
    if (std::regex_match(st.parts[0], verb, kCommand) && std::regex_match(st.parts[1], kBare)) {
      st.parts[1] = verb[1].str() + " " + st.parts[1];
    }
    if (!st.parts[0].empty()) st.parts[0][0] = static_cast<char>(std::toupper(static_cast<unsigned char>(st.parts[0][0])));
  } else if (std::regex_match(s, m, kLeading)) {
    st.parts = {trimmed(m[1].str())};
    st.continues = true;
  }
  for (std::string& p : st.parts) {
    if (!p.empty()) p[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(p[0])));
  }
  return st;
}

Normalized normalize_step(std::string_view sentence);

}  // namespace

Normalized normalize(std::string_view sentence) {
  const Steps st = ordered_steps(sentence);
  if (st.parts.empty()) return normalize_step(sentence);
  Normalized n = normalize(st.parts[0]);
  n.continues = n.continues || st.continues;
  for (std::size_t i = 1; i < st.parts.size(); ++i) {
    Normalized later = normalize(st.parts[i]);
    n.goal = n.goal || later.goal;
    n.notes.insert(n.notes.end(), later.notes.begin(), later.notes.end());
    n.then.push_back(later.text);
    n.then.insert(n.then.end(), later.then.begin(), later.then.end());
  }
  return n;
}

namespace {

Normalized normalize_step(std::string_view sentence) {
  Normalized n;
  std::string s = joined_numbers(without_manner(sentence, n.notes));
  for (const Rewrite& r : rewrites()) {
    if (!std::regex_match(s, r.pattern)) continue;
    s = std::regex_replace(s, r.pattern, r.into, std::regex_constants::format_first_only);
    if (r.says == Rewrite::kGoal) n.goal = true;
    if (r.says == Rewrite::kCorrection) n.correction = true;
    if (!s.empty() && r.into[0] != '$') s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    // An article moved from the start into the sentence is written small.
    for (const char* article : {" The ", " A ", " An "}) {
      for (std::size_t at = s.find(article); at != std::string::npos; at = s.find(article, at + 1)) {
        s[at + 1] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[at + 1])));
      }
    }
  }
  bool restarted = false;  // the sentence's beginning was cut: its new first word starts it
  auto cut = [&](std::string_view prefix) {
    if (!starts_with_nocase(s, prefix)) return false;
    s = trimmed(s.substr(prefix.size()));
    restarted = true;
    return true;
  };
  // A request put as a question is a command: "Could you put X on Y?".
  // "Would you mind putting X on Y?": the verb's plain form.
  for (std::string_view p : {"would you mind ", "do you mind "}) {
    if (!starts_with_nocase(s, p)) continue;
    static const std::vector<std::pair<std::string_view, std::string_view>> kGerunds = {
        {"putting ", "put "}, {"placing ", "place "}, {"stacking ", "stack "}, {"moving ", "move "},
        {"picking ", "pick "}, {"taking ", "take "}, {"setting ", "set "}};
    std::string rest = trimmed(s.substr(p.size()));
    for (const auto& [ing, plain] : kGerunds) {
      if (starts_with_nocase(rest, ing)) {
        s = std::string(plain) + rest.substr(ing.size());
        if (!s.empty() && s.back() == '?') s.back() = '.';
        restarted = true;
        break;
      }
    }
  }
  for (std::string_view p : {"could you ", "can you ", "would you ", "will you ", "i want you to ",
                             "i would like you to ", "i'd like you to "}) {
    if (cut(p)) {
      if (!s.empty() && s.back() == '?') s.back() = '.';
      break;
    }
  }
  for (std::string_view p : {"i'd like ", "i would like ", "i wish ", "i need "}) {
    if (starts_with_nocase(s, p)) {
      s = "I want " + trimmed(s.substr(p.size()));
      break;
    }
  }
  // "The goal is to have X on Y", "The goal is X on Y": a wish; "The goal is
  // that X is on Y", "Make sure X is on Y": the goal stated.
  // "The goal is for X to be on Y": X on Y, the goal.
  {
    static const std::regex kFor(R"(^(?:the goal is|the aim is|the idea is|i want|i would like|i'd like) for (.+?) to (?:be|end up|sit|rest|lie) (.+)$)",
                                 std::regex::ECMAScript | std::regex::icase);
    std::smatch m;
    if (std::regex_match(s, m, kFor)) {
      s = m[1].str() + " is " + m[2].str();
      n.goal = true;
      restarted = true;
    }
  }
  for (std::string_view p : {"the goal is to have ", "the goal is to get ", "the goal is to put ", "the goal is that ",
                             "the goal is: ", "the goal is ", "make sure that ", "make sure ", "ensure that "}) {
    if (!cut(p)) continue;
    std::string lowered = " " + s + " ";
    for (char& c : lowered) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool stated = lowered.find(" is ") != std::string::npos || lowered.find(" are ") != std::string::npos;
    if (p == std::string_view("the goal is to put ")) {
      s = "Put " + s;
    } else if (stated) {
      n.goal = true;
    } else {
      s = "I want " + s;
    }
    break;
  }
  // "X should be on Y", "X must be on Y", "X needs to be on Y": the goal.
  // "X should go on Y", "X ought to be on Y", "X is supposed to be on Y" as well.
  for (std::string_view modal :
       {" should be ", " must be ", " needs to be ", " need to be ", " has to be ", " have to be ", " ought to be ",
        " is supposed to be ", " are supposed to be ", " is to be ", " are to be ", " should go ", " must go ",
        " needs to go ", " need to go ", " has to go ", " have to go ", " ought to go ", " is to go ", " are to go "}) {
    std::string lowered = s;
    for (char& c : lowered) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (std::size_t at = lowered.find(modal); at != std::string::npos) {
      const bool plural = one_of(std::string(modal), {" need to be ", " have to be ", " are supposed to be ", " are to be ",
                                              " need to go ", " have to go ", " are to go "});
      s = s.substr(0, at) + (plural ? " are " : " is ") + s.substr(at + modal.size());
      n.goal = true;
      break;
    }
  }
  if (restarted && !s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  n.text = s;
  return n;
}

}  // namespace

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
