// Reader: one Link Grammar linkage read word by word, each word marked as a
// meaning rule (meaning.h) explains it, so that a rule's reading is complete
// only when every word but determiners and punctuation is used (internal).
#pragma once

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "language/link_parser.h"
#include "language/words.h"

namespace atomplan::language {

class Reader {
 public:
  explicit Reader(const Linkage& l) : l_(l), used_(l.words.size(), 0) {
    for (std::size_t i = 0; i < l.words.size(); ++i) {
      const Word& w = l.words[i];
      if (w.wall || (one_of(w.base, {".", "?", "!", ";", ":"})) || (w.base == "," && w.subscript.empty())) used_[i] = 1;
    }
  }
  const Word& word(int i) const { return l_.words[static_cast<std::size_t>(i)]; }
  const std::string& base(int i) const { return word(i).base; }
  void use(int i) { used_[static_cast<std::size_t>(i)] = 1; }

  // The single word linked to the right (or left) of w by a link of type
  // `type`: its capitals ("S", "MV": Ss*s, MVp) or, with a subtype letter,
  // the label's beginning ("Wg", "Qd").
  int right(int w, std::string_view type) const { return find(w, type, true); }
  int left(int w, std::string_view type) const { return find(w, type, false); }
  bool question_mark() const {
    for (const Word& wd : l_.words) {
      if (wd.base == "?") return true;
    }
    return false;
  }

  // The names a noun phrase at word w stands for: one, or several joined by
  // "and" / commas. Determiners are dropped; adjectives and noun modifiers
  // join the head with '-' ("fixed object" -> fixed-object); proper-noun
  // compounds join without ("Blue Bin" -> BlueBin).
  std::optional<std::vector<std::string>> names(int w) {
    if (w < 0) return std::nullopt;
    const Word& wd = word(w);
    if ((wd.base == "and" || wd.base == ",") && wd.subscript.rfind('j', 0) == 0) {
      if (used_[static_cast<std::size_t>(w)]) return std::vector<std::string>{};
      use(w);
      std::vector<std::string> all;
      for (int m : l_.linked(w, "SJ")) {
        if (used_[static_cast<std::size_t>(m)]) continue;
        auto part = names(m);
        if (!part) return std::nullopt;
        all.insert(all.end(), part->begin(), part->end());
      }
      if (all.empty()) return std::nullopt;
      return all;
    }
    const bool noun = wd.capitalized || wd.subscript.empty() || wd.subscript.rfind('n', 0) == 0 ||
                      wd.entry.find("[?]") != std::string::npos;
    if (!noun || wd.wall || one_of(wd.base, {"i", "you", "it", "what", "which", "where"})) return std::nullopt;
    use(w);
    for (int d : determiners(w)) {
      if (!one_of(base(d), {"which", "what"})) use(d);  // a question's word is not an article
    }
    std::vector<int> compound, modifiers;
    std::vector<int> todo{w};
    while (!todo.empty()) {
      int x = todo.back();
      todo.pop_back();
      for (int g : l_.linked_left(x, "G")) {
        compound.push_back(g);
        todo.push_back(g);
        use(g);
        for (int d : determiners(g)) use(d);
      }
    }
    for (const char* h : {"A", "AN"}) {
      for (int a : l_.linked_left(w, h)) {
        modifiers.push_back(a);
        use(a);
      }
    }
    std::sort(compound.begin(), compound.end());
    std::sort(modifiers.begin(), modifiers.end());
    // The name's words, in the order written, stand together just before its
    // head: anything else between them (a comma of a list: "Base, Gear") is
    // another reading, and so is a conjunction or a punctuation mark
    // ("SnapRing1 and SnapRing2 is ..." names no "SnapRing1andSnapRing2") or a
    // proper-noun part after a modifier. A proper-noun compound part joins as
    // written ("Blue Bin" -> BlueBin), a modifier lower case with '-'
    // ("fixed object" -> fixed-object).
    std::string name;
    bool modified = false;
    for (int x = w - static_cast<int>(compound.size() + modifiers.size()); x < w; ++x) {
      const bool modifier = std::binary_search(modifiers.begin(), modifiers.end(), x);
      if (!modifier && !std::binary_search(compound.begin(), compound.end(), x)) return std::nullopt;
      const Word& part = word(x);
      if (one_of(part.base, {"and", "or", "nor", "but", ",", ";"}) || part.text.empty() ||
          !std::isalnum(static_cast<unsigned char>(part.text[0]))) {
        return std::nullopt;
      }
      if (modifier) {
        name += lower(part.text) + "-";
        modified = true;
      } else if (modified) {
        return std::nullopt;
      } else {
        name += part.text;
      }
    }
    name += modified ? lower(wd.text) : wd.text;
    return std::vector<std::string>{name};
  }

  // One name, or nothing.
  std::optional<std::string> name(int w) {
    auto n = names(w);
    if (!n || n->size() != 1) return std::nullopt;
    return n->front();
  }

  // The first word no rule used, or empty when all are explained.
  std::string unexplained() const {
    for (std::size_t i = 0; i < used_.size(); ++i) {
      if (!used_[i]) return l_.words[i].text;
    }
    return "";
  }

  // Words tied to w by Link Grammar's idiom links ("on top of").
  std::vector<int> idiom(int w) const {
    std::vector<int> out, todo{w};
    while (!todo.empty()) {
      int x = todo.back();
      todo.pop_back();
      for (const Link& k : l_.links) {
        if (k.label.empty() || k.label[0] != '_') continue;
        int other = k.left == x ? k.right : k.right == x ? k.left : -1;
        if (other >= 0 && std::find(out.begin(), out.end(), other) == out.end()) {
          out.push_back(other);
          todo.push_back(other);
        }
      }
    }
    return out;
  }

  const Linkage& linkage() const { return l_; }

  // The determiners of a noun: D, DG, Ds, Dmc ... links from its left.
  std::vector<int> determiners(int w) const {
    std::vector<int> out;
    for (const Link& k : l_.links) {
      if (k.right == w && !k.label.empty() && k.label[0] == 'D' && k.left < w) out.push_back(k.left);
    }
    return out;
  }

 private:
  int find(int w, std::string_view type, bool to_right) const {
    const bool subtype = std::any_of(type.begin(), type.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
    for (const Link& k : l_.links) {
      if ((to_right ? k.left : k.right) != w) continue;
      if (subtype ? k.label.rfind(type, 0) == 0 : k.head() == type) return to_right ? k.right : k.left;
    }
    return -1;
  }

  const Linkage& l_;
  std::vector<char> used_;
};

}  // namespace atomplan::language
