// Process memory, read from /proc (Linux).
#pragma once

#include <cstddef>
#include <cstdio>

#include <unistd.h>

namespace atomplan {

// Resident set size now, in bytes (0 if unknown).
inline std::size_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long pages = 0, resident = 0;
  int n = std::fscanf(f, "%lu %lu", &pages, &resident);
  std::fclose(f);
  return n == 2 ? resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) : 0;
}

}  // namespace atomplan
