// The program's heap on transparent huge pages (util/memory.h). A process of
// its own: the call changes how this process's malloc grows.
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cctype>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "util/memory.h"

namespace atomplan {
namespace {

// The kB of anonymous huge pages in the heap's mappings, from /proc/self/smaps.
long heap_huge_kb() {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool in_heap = false;
  long kb = 0;
  while (std::getline(smaps, line)) {
    if (line.find('-') != std::string::npos && line.find(' ') != std::string::npos &&
        std::isxdigit(static_cast<unsigned char>(line[0]))) {
      in_heap = line.find("[heap]") != std::string::npos;
    } else if (in_heap && line.rfind("AnonHugePages:", 0) == 0) {
      std::istringstream in(line.substr(14));
      long v = 0;
      in >> v;
      kb += v;
    }
  }
  return kb;
}

bool huge_pages_on_request() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string s;
  std::getline(f, s);
  return s.find("[always]") != std::string::npos || s.find("[madvise]") != std::string::npos;
}

TEST(Memory, TheHeapGrowsOnHugePagesWhereTheSystemAllowsIt) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  EXPECT_FALSE(use_huge_pages_for_the_heap());  // the sanitizer's allocator is left alone
  GTEST_SKIP() << "sanitizer build";
#else
  if (!huge_pages_on_request()) GTEST_SKIP() << "transparent huge pages are off on this system";
  ASSERT_TRUE(use_huge_pages_for_the_heap());
  // 8 MiB in small blocks, as a search allocates, each touched.
  std::vector<std::unique_ptr<char[]>> blocks;
  for (int i = 0; i < 8192; ++i) {
    blocks.emplace_back(new char[1024]);
    std::memset(blocks.back().get(), i & 0xff, 1024);
  }
  EXPECT_GE(heap_huge_kb(), 2048) << "no huge page in the heap";
  // And the memory is what was written.
  for (int i = 0; i < 8192; i += 511) EXPECT_EQ(blocks[i][1023], static_cast<char>(i & 0xff));
#endif
}

// The resident set size agrees with /proc/self/status's VmRSS (read apart,
// within what the reads themselves touch) and grows by what is touched.
TEST(Memory, ResidentBytesFollowWhatIsTouched) {
  auto status_rss = []() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line)) {
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6)) * 1024;
    }
    return -1L;
  };
  const std::size_t before = resident_bytes();
  ASSERT_GT(before, 0u);
  EXPECT_NEAR(static_cast<double>(before), static_cast<double>(status_rss()), 512.0 * 1024);
  // Fresh pages of their own (the heap may hold freed memory that is resident).
  constexpr std::size_t kTouched = 32u << 20;
  void* map = mmap(nullptr, kTouched, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(map, MAP_FAILED);
  auto* block = static_cast<char*>(map);
  std::memset(block, 1, kTouched);
  const std::size_t after = resident_bytes();
  EXPECT_GE(after, before + kTouched - (1u << 20));
  EXPECT_LE(after, before + kTouched + kTouched / 4);  // (a sanitizer's shadow of it: an eighth)
  EXPECT_EQ(block[kTouched - 1], 1);
  munmap(map, kTouched);
}

}  // namespace
}  // namespace atomplan
