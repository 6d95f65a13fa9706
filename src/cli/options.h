// What the files that define options share (internal to the command line):
// CLI11, and the checks the options use.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

namespace atomplan::cli {

// A number option's check: finite (NaN and infinities refused, which
// CLI::Range lets through) and within [lo, hi].
inline CLI::Validator finite_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        char* end = nullptr;
        const double d = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0' || !std::isfinite(d) || d < lo || d > hi) {
          return "'" + s + "' is not a number from " + CLI::detail::to_string(lo) + " to " + CLI::detail::to_string(hi);
        }
        return {};
      },
      "FLOAT in [" + CLI::detail::to_string(lo) + " - " + CLI::detail::to_string(hi) + "]");
}

}  // namespace atomplan::cli
