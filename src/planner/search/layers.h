// The order in which breadth-first searches expand a layer (internal).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace atomplan::planner {

// The ids [from, to) of one breadth-first layer, in the order in which it is
// expanded: most goal facts held first, ties in the order reached. Any order
// within a layer keeps breadth-first search complete and optimal (a goal is
// tested when generated); this one tends to reach the goal early in the last.
template <typename Held>
void order_layer(std::size_t from, std::size_t to, Held held, std::vector<std::uint32_t>& out) {
  // A counting sort: a layer's held counts are few and small.
  std::vector<std::uint32_t> count;
  std::vector<std::uint32_t>& key = out;  // each id's count first, then the ids in order
  key.resize(to - from);
  for (std::size_t i = from; i < to; ++i) {
    const auto h = static_cast<std::uint32_t>(held(static_cast<std::uint32_t>(i)));
    key[i - from] = h;
    if (h >= count.size()) count.resize(h + 1, 0);
    ++count[h];
  }
  std::uint32_t start = 0;  // most held first
  for (std::size_t h = count.size(); h-- > 0;) {
    const std::uint32_t c = count[h];
    count[h] = start;
    start += c;
  }
  std::vector<std::uint32_t> ids(to - from);
  for (std::size_t i = from; i < to; ++i) ids[count[key[i - from]]++] = static_cast<std::uint32_t>(i);
  out.swap(ids);
}

}  // namespace atomplan::planner
