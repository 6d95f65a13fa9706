#include "language/vocabulary.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "language/words.h"

namespace atomplan::language {
namespace {

template <std::size_t N>
bool listed(const std::array<std::string_view, N>& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

constexpr std::array<std::string_view, 46> kFunctionWords = {
    "nothing", "something", "anything", "everything", "none",    "all",      "any",     "each",
    "every",   "some",      "it",       "its",        "itself",  "them",     "they",    "this",
    "that",    "these",     "those",    "here",       "there",   "someone",  "anyone",  "everyone",
    "nobody",  "somebody",  "everybody", "noone",     "whatever", "whichever", "one",   "ones",
    "other",   "others",    "both",     "either",     "neither", "thing",    "things",  "stuff",
    "me",      "you",       "we",       "us",         "him",     "her"};

constexpr std::array<std::string_view, 16> kMannerWords = {
    "carefully", "slowly", "gently",  "quickly", "softly",   "firmly",  "gingerly",   "smoothly", "safely",
    "please",    "kindly", "fast",    "precisely", "steadily", "immediately", "again"};

constexpr std::array<std::string_view, 5> kTimeWords = {"now", "currently", "still", "already", "presently"};

constexpr std::array<std::string_view, 27> kUnmodelledRelations = {
    "near",    "next",   "beside",  "besides", "behind", "left",   "right",   "above",  "over",
    "by",      "against", "between", "around", "front",  "close",  "far",     "adjacent", "outside",
    "across",  "along",  "beyond",  "toward",  "towards", "away",  "nearby",  "covered", "touching"};

bool capital_or_number(std::string_view w) {
  if (w.empty()) return false;
  const auto c = static_cast<unsigned char>(w[0]);
  return std::isupper(c) || std::isdigit(c) || c >= 0x80;
}

bool all_lower(std::string_view w) {
  return !w.empty() && std::none_of(w.begin(), w.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)); });
}

std::string letters(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::isalpha(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string digits(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::isdigit(static_cast<unsigned char>(c))) out += c;
  }
  return out;
}

}  // namespace

bool is_function_word(std::string_view k) { return listed(kFunctionWords, k); }
bool is_manner_word(std::string_view k) { return listed(kMannerWords, k); }
bool is_time_word(std::string_view k) { return listed(kTimeWords, k); }
bool is_unmodelled_relation(std::string_view k) { return listed(kUnmodelledRelations, k); }

const std::vector<std::string>& relation_words() {
  static const std::vector<std::string> kWords = {"on", "in", "onto", "into", "under", "below", "beneath", "top",
                                                  "holding", "clear", "empty", "free", "put", "place", "stack",
                                                  "move", "pick"};
  return kWords;
}

std::vector<std::string> words_of(std::string_view sentence) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : sentence) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_' || u >= 0x80) {
      cur += c;
    } else if (!cur.empty()) {
      out.push_back(std::move(cur));
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

bool written_as_name(const std::string& name, const std::vector<std::string>& words, std::string& stray) {
  stray.clear();
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == name) return true;
    // The runs of words starting here that spell the name: run together, or
    // lower case joined by '-'.
    std::string joined = words[i], dashed = lower(words[i]);
    bool proper = capital_or_number(words[i]), modifier = all_lower(words[i]);
    for (std::size_t j = i + 1; j < words.size() && joined.size() < name.size() + 1; ++j) {
      joined += words[j];
      dashed += "-" + lower(words[j]);
      proper = proper && capital_or_number(words[j]);
      modifier = modifier && all_lower(words[j]);
      if ((proper && joined == name) || (modifier && dashed == name)) return true;
      if (key(joined) == key(name) || key(dashed) == key(name)) {
        // The name spans words i..j but is not written as one. The stray word:
        // one of a class that never joins a name (a relation, a manner, a
        // function word), else the first after the head that does not belong
        // to a proper name, else the first.
        for (std::size_t k = i; k <= j && stray.empty(); ++k) {
          const std::string wk = key(words[k]);
          if (is_unmodelled_relation(wk) || is_manner_word(wk) || is_function_word(wk) ||
              !relation_misspelling_of(words[k]).empty()) {
            stray = words[k];
          }
        }
        for (std::size_t k = i + 1; k <= j && stray.empty(); ++k) {
          if (!capital_or_number(words[k])) stray = words[k];
        }
        if (stray.empty()) stray = words[i];
        return false;
      }
    }
  }
  return false;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string misspelling_of(const std::string& name, const std::vector<std::string>& known) {
  const std::string la = letters(name), da = digits(name), ka = key(name);
  if (la.size() < 4) return {};
  const std::size_t limit = la.size() >= 8 ? 2 : 1;
  std::string best;
  std::size_t best_d = limit + 1;
  for (const std::string& k : known) {
    if (key(k) == ka || digits(k) != da) continue;
    const std::string lk = letters(k);
    if (lk.size() == la.size() && lk.compare(0, lk.size() - 1, la, 0, la.size() - 1) == 0) continue;  // BoltA, BoltB
    if (lk + "s" == la || la + "s" == lk) continue;                                                    // plurals
    const std::size_t d = edit_distance(la, lk);
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

std::string relation_misspelling_of(std::string_view word) {
  const std::string w = lower(std::string(word));
  // Words of their own that are one letter from a relation word.
  static const std::vector<std::string> kWords = {"to", "too", "two", "one", "no", "not", "an", "at", "it", "its",
                                                   "bin", "box", "tin", "ten", "top", "tip", "ton", "own", "now",
                                                   "our", "out", "up", "upon", "onto", "into", "off", "of", "or",
                                                   "and", "under", "clean", "place", "plate", "puts", "stick"};
  if (w.size() < 2 || std::find(kWords.begin(), kWords.end(), w) != kWords.end()) return {};
  for (const std::string& r : relation_words()) {
    if (r != w && edit_distance(w, r) == 1 && (r.size() > 2 || w.size() == 3)) return r;
  }
  return {};
}

}  // namespace atomplan::language
