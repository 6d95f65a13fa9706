// MonotoneQueue: the open list of a Dijkstra exploration over whole-number
// keys where no key pushed is below the last key popped (the relaxation
// heuristics' explorations: a fact's cost is its achiever's plus a cost of
// at least 0). Keys below kBuckets go to buckets (Dial's algorithm: the
// unit-cost case, a bucket per plan length); larger keys, which action
// costs bring, to a binary heap.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace atomplan {

class MonotoneQueue {
 public:
  static constexpr int kBuckets = 4096;

  void clear() {
    for (std::size_t i = 0; i < used_; ++i) buckets_[i].clear();
    used_ = cur_ = pos_ = 0;
    heap_.clear();
  }
  void push(int key, std::uint32_t value) {
    if (key < kBuckets) {
      const auto k = static_cast<std::size_t>(key);
      if (k >= used_) {
        if (k >= buckets_.size()) buckets_.resize(k + 1);
        used_ = k + 1;
      }
      buckets_[k].push_back(value);
      return;
    }
    heap_.emplace_back(key, value);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }
  // The entry of the least key (of equal keys, buckets give the first
  // pushed first); false when empty.
  bool pop(int& key, std::uint32_t& value) {
    while (cur_ < used_) {
      const std::vector<std::uint32_t>& b = buckets_[cur_];
      if (pos_ < b.size()) {
        key = static_cast<int>(cur_);
        value = b[pos_++];
        return true;
      }
      ++cur_;
      pos_ = 0;
    }
    if (heap_.empty()) return false;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    key = heap_.back().first;
    value = heap_.back().second;
    heap_.pop_back();
    return true;
  }

 private:
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::size_t used_ = 0, cur_ = 0, pos_ = 0;  // buckets [0, used_) may hold entries; cur_ is being read
  std::vector<std::pair<int, std::uint32_t>> heap_;
};

}  // namespace atomplan
