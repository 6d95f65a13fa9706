// StateRegistry: the lifted searches' store of states (sorted fact lists).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include <absl/container/flat_hash_set.h>

#include "planner/task/task.h"

namespace atomplan::planner {

// Stores states once, by content; ids are dense from 0. The states' facts
// live in chunks that never move, so the store grows smoothly (no doubling
// that would hold the old copy and the new one at once, past a memory limit
// checked between steps).
class StateRegistry {
 public:
  StateRegistry();
  // The id of `s`, and whether it was new.
  std::pair<std::uint32_t, bool> insert(const State& s);
  State get(std::uint32_t id) const;
  std::size_t size() const { return where_.size(); }
  std::size_t bytes() const;

 private:
  struct Hash {
    using is_transparent = void;
    const StateRegistry* r;
    std::size_t operator()(std::uint32_t id) const;
    std::size_t operator()(std::span<const Handle> s) const;
  };
  struct Eq {
    using is_transparent = void;
    const StateRegistry* r;
    bool operator()(std::uint32_t a, std::uint32_t b) const { return a == b; }
    bool operator()(std::uint32_t a, std::span<const Handle> s) const;
    bool operator()(std::span<const Handle> s, std::uint32_t a) const { return (*this)(a, s); }
  };
  static constexpr std::size_t kChunk = std::size_t{1} << 18;  // handles (1 MB)
  struct Where {
    std::uint32_t chunk, offset, length;
  };
  std::span<const Handle> slice(std::uint32_t id) const {
    const Where& w = where_[id];
    return {chunks_[w.chunk].get() + w.offset, w.length};
  }
  std::vector<std::unique_ptr<Handle[]>> chunks_;
  std::vector<std::size_t> chunk_sizes_;
  std::size_t used_ = 0;  // handles used in the last chunk
  std::vector<Where> where_;
  absl::flat_hash_set<std::uint32_t, Hash, Eq> index_;
};

}  // namespace atomplan::planner
