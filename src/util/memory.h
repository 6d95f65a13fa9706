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

// Asks that the heap be backed by transparent huge pages (where the system
// allows it on request, as Debian's default "madvise" does): the heap then
// grows in large steps, and what lies past the next 2 MiB boundary is
// madvise()d MADV_HUGEPAGE. On a virtual machine, where every first touch of
// a 4 KiB page can cost 10 us or more, a planning run that touches a few MiB
// saves milliseconds. Call it first thing in main(); it does nothing under a
// sanitizer (which brings its own allocator) or where the heap is not brk's.
// Returns whether it advised anything.
bool use_huge_pages_for_the_heap();

}  // namespace atomplan
