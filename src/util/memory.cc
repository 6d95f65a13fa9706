#include "util/memory.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace atomplan {

bool use_huge_pages_for_the_heap() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;
#else
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  constexpr int kPad = 64 << 20;  // the heap grows 64 MiB at a time (address space, not memory)
  // Large blocks come from the heap too (not from mmap, page by page), and
  // freed memory stays for reuse instead of being handed back.
  mallopt(M_MMAP_THRESHOLD, kPad);
  mallopt(M_TRIM_THRESHOLD, 4 * kPad);
  mallopt(M_TOP_PAD, kPad);
  auto* here = static_cast<char*>(std::malloc(64));
  if (here == nullptr) return false;
  const auto at = reinterpret_cast<std::uintptr_t>(here);
  const auto brk_now = reinterpret_cast<std::uintptr_t>(sbrk(0));
  bool advised = false;
  if (at < brk_now) {  // from brk's heap
    // A block up to the next huge page boundary, never touched beyond its
    // header and never freed, so that what comes next starts on one.
    const std::uintptr_t boundary = (at + 64 + 4096 + kHuge - 1) & ~(kHuge - 1);
    void* spacer = std::malloc(boundary - at - 64 - 64);
    // When the spacer fit in the heap as it was, the heap has not grown yet:
    // a block of a huge page makes it grow (by the pad), and goes back.
    if (spacer != nullptr && (reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHuge - 1)) <= boundary + kHuge) {
      std::free(std::malloc(kHuge));
    }
    const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHuge - 1);
    if (spacer != nullptr && end > boundary) {
      advised = madvise(reinterpret_cast<void*>(boundary), end - boundary, MADV_HUGEPAGE) == 0;
    }
  }
  std::free(here);
  return advised;
#endif
}

}  // namespace atomplan
