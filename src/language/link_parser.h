// The Link Grammar parser (liblink-grammar, LGPL, linked dynamically), behind
// a small C++ interface: a sentence in, its linkages out, best first.
//
// A linkage is the parser's words (with the dictionary's form, e.g. "is.v",
// "SnapRing1[!<CAPITALIZED-WORDS>]") and the links between them ("Ss*s",
// "Pp", "Js", ...). Each word also carries the text it came from, taken from
// the parser's character offsets, so names keep their case. Loading the
// English dictionary takes a tenth of a second; keep one parser.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "atomplan/result.h"

namespace atomplan::language {

struct Word {
  std::string text;   // as written in the sentence ("SnapRing1", "the")
  std::string entry;  // the dictionary's form ("SnapRing1[!<CAPITALIZED-WORDS>]", "is.v")
  std::string base;   // the entry without subscript or markers, lower case ("snapring1", "is")
  std::string subscript;  // after the '.', if any ("v", "n", "j-n")
  bool wall = false;      // LEFT-WALL / RIGHT-WALL
  bool capitalized = false;  // guessed a proper noun from its capitals
};

struct Link {
  std::string label;  // "Ss*s"
  int left = 0, right = 0;
  std::string head() const;  // the label's leading capitals: "S", "MV", "J"
};

struct Linkage {
  std::vector<Word> words;
  std::vector<Link> links;
  // The words linked to w (either side) by a link whose head is `head`.
  std::vector<int> linked(int w, std::string_view head) const;
  std::vector<int> linked_right(int w, std::string_view head) const;
  std::vector<int> linked_left(int w, std::string_view head) const;
};

class LinkParser {
 public:
  // Opens the English dictionary; an error if it is not installed.
  static Result<std::unique_ptr<LinkParser>> open();
  ~LinkParser();
  LinkParser(const LinkParser&) = delete;
  LinkParser& operator=(const LinkParser&) = delete;

  // Up to `max` complete linkages (no skipped words), best first; empty when
  // the sentence does not parse.
  // `display`, when given, is the text the words' `text` is taken from: the
  // sentence as written when `sentence` is a respelling of it of the same
  // length (e.g. with names capitalized).
  std::vector<Linkage> parse(std::string_view sentence, int max = 20, std::string_view display = {});

 private:
  LinkParser() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atomplan::language
