// Bit sets packed in 64-bit words (fact sets, states).
#pragma once

#include <cstddef>
#include <cstdint>

namespace atomplan {

// Calls fn(i) for each bit i set in words[0 .. n), in increasing order.
template <typename Fn>
inline void for_each_bit(const std::uint64_t* words, std::size_t n, Fn&& fn) {
  for (std::size_t w = 0; w < n; ++w) {
    for (std::uint64_t word = words[w]; word != 0; word &= word - 1) {
      fn(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(word))));
    }
  }
}

inline void set_bit(std::uint64_t* words, std::uint32_t i) { words[i / 64] |= std::uint64_t{1} << (i % 64); }
inline void clear_bit(std::uint64_t* words, std::uint32_t i) { words[i / 64] &= ~(std::uint64_t{1} << (i % 64)); }
inline bool test_bit(const std::uint64_t* words, std::uint32_t i) { return (words[i / 64] >> (i % 64)) & 1U; }

}  // namespace atomplan
