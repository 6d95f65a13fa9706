// Small word helpers shared by the English reader (internal).
#pragma once

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>
#include <string_view>

namespace atomplan::language {

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Letters and digits only, lower case: the key names are matched on.
inline std::string key(std::string_view s) {
  std::string k;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return k;
}

inline bool one_of(const std::string& s, std::initializer_list<std::string_view> options) {
  return std::any_of(options.begin(), options.end(), [&](std::string_view o) { return s == o; });
}

inline bool is_robot(const std::string& name) { return one_of(lower(name), {"robot", "gripper", "hand"}); }

}  // namespace atomplan::language
