// ChunkedVector: append-only storage of fixed-size records in chunks.
//
// Growing never moves what is stored (pointers stay valid while the search
// keeps appending) and touches each page once; a std::vector that doubles
// copies everything and faults fresh pages at every growth, which shows in a
// search that stores millions of states.
//
// Chunks are large (2^kChunkShift records), and a program that plans many
// times in one thread would otherwise have the C library give each one back
// to the system at the end of a call and fault it in again at the next (a
// third of a small planning call). So a freed chunk is kept for the next
// ChunkedVector of the same thread that needs one of its size: at most
// kCachedBytes (2 MB, a small search's tables) a thread are kept
// (ChunkCache below).
#pragma once

#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace atomplan {

// The chunks a thread's ChunkedVectors gave back, by size, for the next
// ones to take.
class ChunkCache {
 public:
  static constexpr std::size_t kCachedBytes = std::size_t{2} << 20;
  static std::unique_ptr<std::byte[]> take(std::size_t bytes) {
    auto& c = mine();
    for (std::size_t i = c.chunks.size(); i-- > 0;) {
      if (c.chunks[i].bytes == bytes) {
        std::unique_ptr<std::byte[]> p = std::move(c.chunks[i].data);
        c.chunks.erase(c.chunks.begin() + static_cast<std::ptrdiff_t>(i));
        c.held -= bytes;
        return p;
      }
    }
    return std::make_unique_for_overwrite<std::byte[]>(bytes);
  }
  static void give(std::unique_ptr<std::byte[]> p, std::size_t bytes) {
    if (gone()) return;  // the thread's cache is destroyed already: freed
    auto& c = mine();
    if (c.held + bytes > kCachedBytes) return;  // freed
    c.held += bytes;
    c.chunks.push_back({std::move(p), bytes});
  }
  // What the calling thread holds now.
  static std::size_t held() { return mine().held; }

 private:
  struct Chunk {
    std::unique_ptr<std::byte[]> data;
    std::size_t bytes;
  };
  struct Cache {
    std::vector<Chunk> chunks;
    std::size_t held = 0;
    ~Cache() { gone() = true; }
  };
  // Trivially destructible: still readable after the thread's Cache is gone.
  static bool& gone() {
    thread_local bool g = false;
    return g;
  }
  static Cache& mine() {
    thread_local Cache c;
    return c;
  }
};

template <typename T, std::size_t kChunkShift = 15>
class ChunkedVector {
  static_assert(std::is_trivially_copyable_v<T> && alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);

 public:
  // Each record is `stride` values of T.
  explicit ChunkedVector(std::size_t stride = 1) : stride_(stride) {}
  ChunkedVector(ChunkedVector&& o) noexcept
      : stride_(o.stride_), size_(o.size_), chunks_(std::move(o.chunks_)) {
    o.size_ = 0;
    o.chunks_.clear();
  }
  ChunkedVector& operator=(ChunkedVector&& o) noexcept {
    if (this != &o) {
      release();
      stride_ = o.stride_;
      size_ = o.size_;
      chunks_ = std::move(o.chunks_);
      o.size_ = 0;
      o.chunks_.clear();
    }
    return *this;
  }
  ~ChunkedVector() { release(); }

  std::size_t size() const { return size_; }
  const T* operator[](std::size_t i) const { return chunk(i >> kChunkShift) + (i & kMask) * stride_; }
  T* operator[](std::size_t i) { return chunk(i >> kChunkShift) + (i & kMask) * stride_; }

  // Appends a record (uninitialised) and returns it.
  T* push_back() {
    if ((size_ >> kChunkShift) == chunks_.size()) [[unlikely]] add_chunk();
    return (*this)[size_++];
  }
  void push_back(const T* record) {
    T* r = push_back();
    for (std::size_t i = 0; i < stride_; ++i) r[i] = record[i];
  }
  std::size_t bytes() const { return chunks_.size() * chunk_bytes(); }

 private:
  static constexpr std::size_t kMask = (std::size_t{1} << kChunkShift) - 1;
  std::size_t chunk_bytes() const { return (std::size_t{1} << kChunkShift) * stride_ * sizeof(T); }
  T* chunk(std::size_t c) const { return reinterpret_cast<T*>(chunks_[c].get()); }
  // Out of line: the common push_back stays small enough to inline.
  [[gnu::noinline]] void add_chunk() { chunks_.push_back(ChunkCache::take(chunk_bytes())); }
  void release() {
    for (auto& c : chunks_) ChunkCache::give(std::move(c), chunk_bytes());
    chunks_.clear();
  }
  std::size_t stride_;
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<std::byte[]>> chunks_;
};

}  // namespace atomplan
