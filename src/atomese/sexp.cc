#include "atomese/sexp.h"

#include <cctype>

namespace atomplan::atomese {

char SexpReader::get() {
  char c = s_[pos_++];
  if (c == '\n') {
    ++line_;
    col_ = 1;
  } else {
    ++col_;
  }
  return c;
}

Error SexpReader::skip_space_impl(int depth) {
  long pending_datums = 0;
  int pending_line = 0, pending_col = 0;
  while (pos_ < s_.size()) {
    char c = s_[pos_];
    if (std::isspace(static_cast<unsigned char>(c))) {
      get();
    } else if (c == ';') {
      while (pos_ < s_.size() && s_[pos_] != '\n') get();
    } else if (c == '#' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '|') {
      int l = line_, k = col_;
      get();
      get();
      int nesting = 1;
      while (nesting > 0) {
        if (pos_ + 1 >= s_.size()) return error_at("unterminated block comment '#|'", l, k);
        if (s_[pos_] == '|' && s_[pos_ + 1] == '#') {
          get();
          get();
          --nesting;
        } else if (s_[pos_] == '#' && s_[pos_ + 1] == '|') {
          get();
          get();
          ++nesting;
        } else {
          get();
        }
      }
    } else if (c == '#' && pos_ + 1 < s_.size() && s_[pos_ + 1] == ';') {
      // A datum comment: counted, and its datum skipped when reached, so
      // that "#; #; a b" comments out both without recursion.
      if (pending_datums == 0) {
        pending_line = line_;
        pending_col = col_;
      }
      get();
      get();
      ++pending_datums;
    } else if (pending_datums > 0 && c != ')' && c != ']') {
      Sexp ignored;
      if (auto e = parse(ignored, depth + 1); !e.message.empty()) return e;
      --pending_datums;
    } else {
      break;
    }
  }
  if (pending_datums > 0) return error_at("'#;' comments out nothing", pending_line, pending_col);
  return {};
}

Error SexpReader::parse(Sexp& out, int depth) {
  if (depth > kMaxDepth) return error("expressions nested deeper than " + std::to_string(kMaxDepth) + " levels");
  out.line = line_;
  out.column = col_;
  char c = s_[pos_];
  if (c == '(' || c == '[') {
    char close = c == '(' ? ')' : ']';
    int l = line_, k = col_;
    get();
    out.kind = Sexp::Kind::kList;
    for (;;) {
      if (auto e = skip_space_impl(depth); !e.message.empty()) return e;
      if (pos_ >= s_.size()) return error_at(std::string("'") + c + "' is never closed", l, k);
      if (s_[pos_] == ')' || s_[pos_] == ']') {
        if (s_[pos_] != close) return error(std::string("'") + s_[pos_] + "' closes '" + c + "'");
        get();
        return {};
      }
      Sexp child;
      if (auto e = parse(child, depth + 1); !e.message.empty()) return e;
      out.children.push_back(std::move(child));
    }
  }
  if (c == '"') return parse_string(out);
  if (c == '\'' || c == '`') {
    get();
    out.kind = Sexp::Kind::kQuote;
    if (auto e = skip_space_impl(depth); !e.message.empty()) return e;
    if (pos_ >= s_.size()) return error("quote with nothing after it");
    Sexp datum;
    if (auto e = parse(datum, depth + 1); !e.message.empty()) return e;
    out.children.push_back(std::move(datum));
    return {};
  }
  // A symbol or a number: everything up to a delimiter.
  std::size_t start = pos_;
  while (pos_ < s_.size()) {
    char d = s_[pos_];
    if (std::isspace(static_cast<unsigned char>(d)) || d == '(' || d == ')' || d == '[' || d == ']' || d == '"' ||
        d == ';') {
      break;
    }
    get();
  }
  // Nothing read: a closing bracket with nothing open (the callers stop at
  // the closing bracket of a list), never an empty symbol.
  if (pos_ == start) return error(std::string("unexpected '") + s_[pos_] + "' with no matching opening bracket");
  out.text = std::string(s_.substr(start, pos_ - start));
  out.kind = looks_numeric(out.text) ? Sexp::Kind::kNumber : Sexp::Kind::kSymbol;
  return {};
}

bool SexpReader::looks_numeric(const std::string& t) {
  std::size_t i = (t[0] == '-' || t[0] == '+') ? 1 : 0;
  if (i >= t.size()) return false;
  bool digit = false;
  for (; i < t.size(); ++i) {
    char d = t[i];
    if (std::isdigit(static_cast<unsigned char>(d))) {
      digit = true;
    } else if (d != '.' && d != 'e' && d != 'E' && d != '-' && d != '+') {
      return false;
    }
  }
  return digit;
}

Error SexpReader::parse_string(Sexp& out) {
  int l = line_, k = col_;
  get();
  out.kind = Sexp::Kind::kString;
  for (;;) {
    if (pos_ >= s_.size()) return error_at("unterminated string", l, k);
    char c = get();
    if (c == '"') return {};
    if (c != '\\') {
      out.text.push_back(c);
      continue;
    }
    if (pos_ >= s_.size()) return error_at("unterminated string", l, k);
    char e = get();
    switch (e) {
      case 'n':
        out.text.push_back('\n');
        break;
      case 't':
        out.text.push_back('\t');
        break;
      case 'r':
        out.text.push_back('\r');
        break;
      case '0':
        out.text.push_back('\0');
        break;
      case '\\':
        out.text.push_back('\\');
        break;
      case '"':
        out.text.push_back('"');
        break;
      case '\n':  // line continuation
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) get();
        break;
      default:
        return error(std::string("unknown escape '\\") + e + "' in string");
    }
  }
}

Status SexpReader::skip_space() {
  Error e = skip_space_impl();
  if (!e.message.empty()) return e;
  return Ok{};
}

void SexpReader::skip_to(std::size_t offset) {
  while (pos_ < offset && pos_ < s_.size()) get();
}

Result<Sexp> SexpReader::next() {
  if (at_end()) return error("expected a form, found the end of the text");
  Sexp form;
  if (Error e = parse(form, 0); !e.message.empty()) return e;
  return form;
}

Result<std::vector<Sexp>> parse_sexps(std::string_view text, const std::string& file) {
  SexpReader r(text, file);
  std::vector<Sexp> forms;
  for (;;) {
    if (Status s = r.skip_space(); !s) return s.error();
    if (r.at_end()) return forms;
    Result<Sexp> f = r.next();
    if (!f) return f.error();
    forms.push_back(std::move(f.value()));
  }
}

}  // namespace atomplan::atomese
