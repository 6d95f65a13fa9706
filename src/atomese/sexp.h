// S-expressions: the syntax layer of Atomese, with source positions.
//
// parse_sexps() turns text into a list of top-level forms; it knows Scheme's
// lexical rules that OpenCog files use (strings with escapes, ';' and '#| |#'
// comments, '#;' datum comments, quoted symbols) and nothing of their meaning.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "atomplan/result.h"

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

// Reads the top-level forms of a text one at a time, so that a caller can
// also take a form by another route (the reader's fast path for plain atoms)
// and skip over it. Errors carry the file, line and column.
class SexpReader {
 public:
  SexpReader(std::string_view text, std::string file) : s_(text), file_(std::move(file)) {}

  // Skips whitespace and comments; false (with the error) on a bad comment.
  Status skip_space();
  bool at_end() const { return pos_ >= s_.size(); }
  std::size_t offset() const { return pos_; }
  int line() const { return line_; }
  int column() const { return col_; }
  // Moves forward to `offset`, keeping line and column right.
  void skip_to(std::size_t offset);
  // Parses the form at the current position (after skip_space()).
  Result<Sexp> next();

 private:
  static constexpr int kMaxDepth = 1000;
  Error error(std::string msg) const { return Error{std::move(msg), file_, line_, col_}; }
  Error error_at(std::string msg, int line, int col) const { return Error{std::move(msg), file_, line, col}; }
  char get();
  Error skip_space_impl(int depth = 0);
  Error parse(Sexp& out, int depth);
  Error parse_string(Sexp& out);
  static bool looks_numeric(const std::string& t);

  std::string_view s_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

// Parses every top-level form of `text`. Errors carry `file`, line and column.
Result<std::vector<Sexp>> parse_sexps(std::string_view text, const std::string& file = "");

}  // namespace atomplan::atomese
