// S-expressions: the syntax layer of Atomese, with source positions.
//
// parse_sexps() turns text into a list of top-level forms; it knows Scheme's
// lexical rules that OpenCog files use (strings with escapes, ';' and '#| |#'
// comments, '#;' datum comments, quoted symbols) and nothing of their meaning.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace atomplan::atomese {

struct Sexp {
  enum class Kind { kList, kSymbol, kString, kNumber, kQuote };
  Kind kind = Kind::kList;
  std::string text;            // symbol name, string contents, number literal
  std::vector<Sexp> children;  // list members; the quoted datum for kQuote
  int line = 0;
  int column = 0;

  bool is_symbol(std::string_view s) const { return kind == Kind::kSymbol && text == s; }
  // The head symbol of a list form, or "" if it has none.
  std::string_view head() const {
    return kind == Kind::kList && !children.empty() && children[0].kind == Kind::kSymbol
               ? std::string_view(children[0].text)
               : std::string_view{};
  }
};

// Parses every top-level form of `text`. Errors carry `file`, line and column.
Result<std::vector<Sexp>> parse_sexps(std::string_view text, const std::string& file = "");

}  // namespace atomplan::atomese
