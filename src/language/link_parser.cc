#include "language/link_parser.h"

#include <algorithm>
#include <cctype>

#include <cctype>
#include <clocale>

#include <link-grammar/link-includes.h>

namespace atomplan::language {

std::string Link::head() const {
  std::size_t n = 0;
  while (n < label.size() && std::isupper(static_cast<unsigned char>(label[n]))) ++n;
  return label.substr(0, n);
}

std::vector<int> Linkage::linked(int w, std::string_view head) const {
  std::vector<int> r;
  for (const Link& l : links) {
    if (l.head() != head) continue;
    if (l.left == w) r.push_back(l.right);
    if (l.right == w) r.push_back(l.left);
  }
  return r;
}

std::vector<int> Linkage::linked_right(int w, std::string_view head) const {
  std::vector<int> r;
  for (const Link& l : links) {
    if (l.left == w && l.head() == head) r.push_back(l.right);
  }
  return r;
}

std::vector<int> Linkage::linked_left(int w, std::string_view head) const {
  std::vector<int> r;
  for (const Link& l : links) {
    if (l.right == w && l.head() == head) r.push_back(l.left);
  }
  return r;
}

struct LinkParser::Impl {
  Dictionary dict = nullptr;
  Parse_Options opts = nullptr;
  ~Impl() {
    if (opts) parse_options_delete(opts);
    if (dict) dictionary_delete(dict);
  }
};

namespace {
// Link Grammar reports through a global handler: keep errors, drop the
// informational messages (locale notices and the like).
std::string last_error;
void on_message(lg_errinfo* e, void*) {
  if (e->severity <= lg_Error && e->text) last_error = e->text;
}
}  // namespace

Result<std::unique_ptr<LinkParser>> LinkParser::open() {
  lg_error_set_handler(on_message, nullptr);
  // The parser needs a UTF-8 locale; C.UTF-8 always exists.
  std::setlocale(LC_CTYPE, "C.UTF-8");
  std::unique_ptr<LinkParser> p(new LinkParser());
  p->impl_ = std::make_unique<Impl>();
  p->impl_->dict = dictionary_create_lang("en");
  if (!p->impl_->dict) {
    return Error{"cannot open Link Grammar's English dictionary (Debian package link-grammar-dictionaries-en)" +
                 (last_error.empty() ? std::string() : ": " + last_error)};
  }
  Parse_Options o = parse_options_create();
  parse_options_set_verbosity(o, 0);
  parse_options_set_linkage_limit(o, 100);
  parse_options_set_min_null_count(o, 0);
  parse_options_set_max_null_count(o, 0);
  parse_options_set_max_parse_time(o, 2);
  p->impl_->opts = o;
  return p;
}

LinkParser::~LinkParser() = default;

namespace {
// The byte offset of code point `chars` in UTF-8 text (-1 if out of range).
long byte_offset(const std::string& s, long chars) {
  if (chars < 0) return -1;
  long seen = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;  // a continuation byte
    if (seen == chars) return static_cast<long>(i);
    ++seen;
  }
  return seen == chars ? static_cast<long>(s.size()) : -1;
}
}  // namespace

std::vector<Linkage> LinkParser::parse(std::string_view text, int max, std::string_view display) {
  std::vector<Linkage> out;
  // Link Grammar reads a C string, and fails on some that hold no word.
  if (text.find('\0') != std::string_view::npos ||
      std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); })) {
    return out;
  }
  std::string s(text);
  const std::string shown(display.size() == text.size() ? display : text);
  Sentence sent = sentence_create(s.c_str(), impl_->dict);
  if (!sent) return out;
  if (sentence_split(sent, impl_->opts) < 0) {
    sentence_delete(sent);
    return out;
  }
  const int n = sentence_parse(sent, impl_->opts);
  for (int i = 0; i < n && static_cast<int>(out.size()) < max; ++i) {
    ::Linkage lk = linkage_create(i, sent, impl_->opts);
    if (!lk) continue;
    Linkage l;
    const int words = static_cast<int>(linkage_get_num_words(lk));
    for (int w = 0; w < words; ++w) {
      Word word;
      word.entry = linkage_get_word(lk, w);
      word.wall = word.entry == "LEFT-WALL" || word.entry == "RIGHT-WALL";
      // Link Grammar gives offsets in characters (code points), not bytes.
      const auto a = byte_offset(s, static_cast<long>(linkage_get_word_char_start(lk, static_cast<WordIdx>(w))));
      const auto b = byte_offset(s, static_cast<long>(linkage_get_word_char_end(lk, static_cast<WordIdx>(w))));
      if (!word.wall && a >= 0 && b >= a && static_cast<std::size_t>(b) <= s.size()) {
        word.text = shown.substr(static_cast<std::size_t>(a), static_cast<std::size_t>(b - a));
      }
      std::string e = word.entry;
      word.capitalized = e.find("CAPITALIZED") != std::string::npos;
      if (auto br = e.find('['); br != std::string::npos && br > 0) {
        std::string rest = e.substr(br);
        e = e.substr(0, br);
        if (auto dot = rest.find("]."); dot != std::string::npos) word.subscript = rest.substr(dot + 2);
      }
      if (auto dot = e.find('.'); dot != std::string::npos && dot > 0) {
        word.subscript = e.substr(dot + 1);
        e = e.substr(0, dot);
      }
      for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      word.base = e;
      if (word.text.empty() && !word.wall) word.text = word.base;
      l.words.push_back(std::move(word));
    }
    const int links = static_cast<int>(linkage_get_num_links(lk));
    for (int k = 0; k < links; ++k) {
      l.links.push_back(Link{linkage_get_link_label(lk, k), static_cast<int>(linkage_get_link_lword(lk, k)),
                             static_cast<int>(linkage_get_link_rword(lk, k))});
    }
    linkage_delete(lk);
    out.push_back(std::move(l));
  }
  sentence_delete(sent);
  return out;
}

}  // namespace atomplan::language
