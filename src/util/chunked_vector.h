// ChunkedVector: append-only storage of fixed-size records in chunks.
//
// Growing never moves what is stored (pointers stay valid while the search
// keeps appending) and touches each page once; a std::vector that doubles
// copies everything and faults fresh pages at every growth, which shows in a
// search that stores millions of states.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace atomplan {

template <typename T, std::size_t kChunkShift = 15>
class ChunkedVector {
 public:
  // Each record is `stride` values of T.
  explicit ChunkedVector(std::size_t stride = 1) : stride_(stride) {}

  std::size_t size() const { return size_; }
  const T* operator[](std::size_t i) const { return chunks_[i >> kChunkShift].get() + (i & kMask) * stride_; }
  T* operator[](std::size_t i) { return chunks_[i >> kChunkShift].get() + (i & kMask) * stride_; }

  // Appends a record (uninitialised for trivial T) and returns it.
  T* push_back() {
    if ((size_ >> kChunkShift) == chunks_.size()) [[unlikely]] add_chunk();
    return (*this)[size_++];
  }
  void push_back(const T* record) {
    T* r = push_back();
    for (std::size_t i = 0; i < stride_; ++i) r[i] = record[i];
  }
  std::size_t bytes() const { return chunks_.size() * (std::size_t{1} << kChunkShift) * stride_ * sizeof(T); }

 private:
  static constexpr std::size_t kMask = (std::size_t{1} << kChunkShift) - 1;
  // Out of line: the common push_back stays small enough to inline.
  [[gnu::noinline]] void add_chunk() {
    chunks_.push_back(std::make_unique_for_overwrite<T[]>((std::size_t{1} << kChunkShift) * stride_));
  }
  std::size_t stride_;
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<T[]>> chunks_;
};

}  // namespace atomplan
