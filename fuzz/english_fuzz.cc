// Fuzz target: the English interpreter (Link Grammar and atomplan's rules):
// any bytes give an interpretation or a reason, and never a name the
// sentence does not hold.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "language/english.h"
#include "language/link_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace atomplan::language;
  static std::unique_ptr<LinkParser> parser = [] {
    auto made = LinkParser::open();
    if (!made) __builtin_trap();  // the dictionary must be installed
    return std::move(made.value());
  }();
  static auto interpreter = std::make_unique<Interpreter>(*parser);
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const Interpretation& in : interpreter->interpret_text(text)) {
    if (in.kind == SentenceKind::kUnknown && in.error.empty()) __builtin_trap();  // a refusal says why
    for (const Fact& f : in.facts) {
      for (const std::string& name : f.args) {
        // A name is written in the sentence (matching ignores case and spaces).
        if (name != "robot" && !name.empty() && text.find(name) == std::string::npos) {
          std::string lower_text = text, lower_name = name;
          for (char& c : lower_text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
          for (char& c : lower_name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
          std::string squeezed;
          for (char c : lower_text) {
            if (c != ' ') squeezed += c;
          }
          std::string name_part = lower_name.substr(0, lower_name.find('-'));
          if (squeezed.find(name_part) == std::string::npos) __builtin_trap();
        }
      }
    }
  }
  return 0;
}
