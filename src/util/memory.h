// Process memory, read from /proc (Linux).
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>

namespace atomplan {

// Resident set size now, in bytes (0 if unknown). Read with read(2) and
// parsed by hand: fscanf would bring 35 KB of code into the planner's pages.
inline std::size_t resident_bytes() {
  const int fd = open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buf[128];
  const ssize_t n = read(fd, buf, sizeof buf - 1);
  close(fd);
  if (n <= 0) return 0;
  buf[n] = 0;
  const char* p = buf;
  while (*p != 0 && *p != ' ') ++p;  // the first field is the program's size
  while (*p == ' ') ++p;
  std::size_t pages = 0;
  for (; *p >= '0' && *p <= '9'; ++p) pages = pages * 10 + static_cast<std::size_t>(*p - '0');
  return pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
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
