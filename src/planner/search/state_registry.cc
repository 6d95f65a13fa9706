#include "planner/search/state_registry.h"

#include <algorithm>
#include <cstring>

namespace atomplan::planner {

namespace {
std::size_t hash_span(std::span<const Handle> s) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ s.size();
  for (Handle x : s) {
    h ^= x.id + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  }
  return static_cast<std::size_t>(h ^ (h >> 29));
}
}  // namespace

StateRegistry::StateRegistry() : index_(0, Hash{this}, Eq{this}) {}

std::size_t StateRegistry::Hash::operator()(std::uint32_t id) const { return hash_span(r->slice(id)); }
std::size_t StateRegistry::Hash::operator()(std::span<const Handle> s) const { return hash_span(s); }
bool StateRegistry::Eq::operator()(std::uint32_t a, std::span<const Handle> s) const {
  auto x = r->slice(a);
  return std::equal(x.begin(), x.end(), s.begin(), s.end());
}

std::pair<std::uint32_t, bool> StateRegistry::insert(const State& s) {
  std::span<const Handle> key(s);
  auto it = index_.find(key);
  if (it != index_.end()) return {*it, false};
  auto id = static_cast<std::uint32_t>(size());
  if (chunks_.empty() || used_ + s.size() > chunk_sizes_.back()) {
    const std::size_t n = std::max(kChunk, s.size());
    chunks_.push_back(std::make_unique_for_overwrite<Handle[]>(n));
    chunk_sizes_.push_back(n);
    used_ = 0;
  }
  std::copy(s.begin(), s.end(), chunks_.back().get() + used_);
  where_.push_back(Where{static_cast<std::uint32_t>(chunks_.size() - 1), static_cast<std::uint32_t>(used_),
                         static_cast<std::uint32_t>(s.size())});
  used_ += s.size();
  index_.insert(id);
  return {id, true};
}

State StateRegistry::get(std::uint32_t id) const {
  auto x = slice(id);
  return State(x.begin(), x.end());
}

std::size_t StateRegistry::bytes() const {
  std::size_t chunks = 0;
  for (std::size_t n : chunk_sizes_) chunks += n * sizeof(Handle);
  return chunks + where_.capacity() * sizeof(Where) + index_.capacity() * 5;
}

}  // namespace atomplan::planner
