// PackedStates: the grounded searches' state table. The loops over a state's
// words are compiled for its width (the template members below), and that
// specialisation stays here, in the table.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "planner/grounding/grounded_task.h"
#include "planner/analysis/symmetry.h"
#include "util/chunked_vector.h"

namespace atomplan::planner {

// The grounded searches' store of packed states: each state once (by its
// canonical form when symmetries are given), with the parent and operator
// that first reached it, in chunked storage that never moves.
//
// Duplicates are found through an open-addressing table of its own: a slot
// is 8 bytes, the upper 32 bits of the state's hash beside its id, probed
// linearly; a key is read only when those 32 bits agree, and growing rehashes
// from the slots alone, never touching the states.
class PackedStates {
 public:
  PackedStates(std::size_t words, const ObjectSymmetries* symmetries);
  std::size_t words() const { return words_; }
  std::size_t size() const { return size_; }
  const std::uint64_t* bits(std::uint32_t id) const { return data_[id]; }
  std::uint32_t parent(std::uint32_t id) const { return links_[id][0]; }
  std::uint32_t op(std::uint32_t id) const { return links_[id][1]; }
  void set_parent(std::uint32_t id, std::uint32_t parent, std::uint32_t op) {
    links_[id][0] = parent;
    links_[id][1] = op;
  }
  // Where a successor is written before insert().
  std::uint64_t* scratch() { return scratch_.data(); }
  // The id of the state in scratch(), and whether it is new (a new state
  // gets `parent` and `op`).
  std::pair<std::uint32_t, bool> insert(std::uint32_t parent, std::uint32_t op);
  // The same for a batch (a state's successors): begin_batch(n), write
  // successor k at batch(k), stage(k, ...) each (its key is hashed and its
  // slot fetched into the cache, so that the misses overlap), then
  // insert_staged(k, ...) in order: the same ids as insert() one by one.
  void begin_batch(std::size_t n);
  std::uint64_t* batch(std::size_t k) { return batch_bits_.data() + k * words_; }
  void stage(std::size_t k, std::uint32_t parent, std::uint32_t op);
  // Optional, between stage() and insert_staged(): fetches the state the
  // first slot that agrees with successor k names.
  void fetch_staged(std::size_t k) const;
  // Whether the table has outgrown the caches (256 K slots, 2 MB), so that
  // fetch_staged() pays.
  bool large() const { return log_capacity_ > 18; }
  std::pair<std::uint32_t, bool> insert_staged(std::size_t k, std::uint32_t parent, std::uint32_t op);
  // The same for states of W words (W = words()) and keys of S more words
  // (S = 0 without symmetries, else key_words() - words()), known when
  // compiled: the loops over words unroll. W = 0: any size.
  template <std::size_t W, std::size_t S>
  void stage_fixed(std::size_t k, std::uint32_t parent, std::uint32_t op);
  template <std::size_t W, std::size_t S>
  std::pair<std::uint32_t, bool> insert_staged_fixed(std::size_t k, std::uint32_t parent, std::uint32_t op);
  // The signature words of the keys (0 without symmetries).
  std::size_t signature_words() const { return symmetries_ ? sig_words_ : 0; }
  // The transitions from state 0 to `id`.
  std::vector<Transition> path(std::uint32_t id, const GroundedTask& g) const;
  std::size_t bytes() const;

 private:
  // With symmetries a key is the state's facts outside the classes (read
  // from data_ through the mask) and its signatures (kept in sigs_).
  // (All with W and S as in stage_fixed().)
  template <std::size_t W, std::size_t S>
  bool same_key(std::uint32_t id, const std::uint64_t* key) const;
  // The key of `bits` (written to `key_out` with symmetries, else `bits`
  // itself) and the upper 32 bits of its hash.
  template <std::size_t W, std::size_t S>
  const std::uint64_t* make_key(const std::uint64_t* bits, std::uint32_t parent, std::uint32_t op,
                                std::uint64_t* key_out, std::uint64_t& tag) const;
  template <std::size_t W, std::size_t S>
  std::pair<std::uint32_t, bool> place(const std::uint64_t* bits, const std::uint64_t* key, std::uint64_t tag,
                                       std::uint32_t parent, std::uint32_t op);
  template <std::size_t W, std::size_t S>
  std::uint64_t hash_words(const std::uint64_t* w) const;
  void grow();

  std::size_t words_;
  const ObjectSymmetries* symmetries_;
  std::size_t key_words_;  // words_, or the symmetries' key length
  std::size_t sig_words_;  // key_words_ - words_
  const std::uint64_t* outside_ = nullptr;  // with symmetries: the mask of the facts outside the classes
  std::size_t size_ = 0;
  ChunkedVector<std::uint64_t> data_;  // the states as reached, words_ words each
  ChunkedVector<std::uint64_t> sigs_;  // with symmetries: each state's signatures
  ChunkedVector<std::uint32_t> links_;  // parent, operator
  std::vector<std::uint64_t> scratch_, key_scratch_;
  std::vector<std::uint64_t> batch_bits_, batch_keys_, batch_tags_;
  std::vector<std::uint64_t> slots_;  // 0 = empty, else hash32 << 32 | (id + 1)
  // The unsorted signatures of the state last expanded (see make_key).
  mutable std::uint32_t gathered_of_ = ~std::uint32_t{0};
  mutable std::uint64_t gathered_ = 0;
  unsigned log_capacity_ = 0;
};

// ---- the members compiled for a state width W and a key of S more words

template <std::size_t W, std::size_t S>
std::uint64_t PackedStates::hash_words(const std::uint64_t* w) const {
  const std::size_t n = W != 0 ? W + S : key_words_;
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h = (h ^ w[i]) * 0x9e3779b97f4a7c15ULL;
    h ^= h >> 29;
  }
  return h * 0xbf58476d1ce4e5b9ULL;
}

template <std::size_t W, std::size_t S>
bool PackedStates::same_key(std::uint32_t id, const std::uint64_t* key) const {
  const std::size_t words = W != 0 ? W : words_;
  const std::uint64_t* b = data_[id];
  if (W != 0 ? S == 0 : symmetries_ == nullptr) {
    for (std::size_t i = 0; i < words; ++i) {
      if (b[i] != key[i]) return false;
    }
    return true;
  }
  std::uint64_t differ = 0;  // a few words: compared at once, without a branch each
  for (std::size_t i = 0; i < words; ++i) differ |= (b[i] & outside_[i]) ^ key[i];
  const std::uint64_t* sig = sigs_[id];
  const std::size_t sig_words = W != 0 ? S : sig_words_;
  for (std::size_t i = 0; i < sig_words; ++i) differ |= sig[i] ^ key[words + i];
  return differ == 0;
}

template <std::size_t W, std::size_t S>
const std::uint64_t* PackedStates::make_key(const std::uint64_t* bits, std::uint32_t parent, std::uint32_t op,
                                            std::uint64_t* key_out, std::uint64_t& tag) const {
  const std::uint64_t* key = bits;
  if (W != 0 ? S != 0 : symmetries_ != nullptr) {
    if (size_ != 0 && symmetries_->keeps_signatures(op)) {
      symmetries_->canonicalize_from<W>(bits, sigs_[parent], key_out);
    } else if (size_ != 0 && symmetries_->steps_one(op)) {
      if (gathered_of_ != parent) {  // once per expanded state
        gathered_ = symmetries_->gather(data_[parent]);
        gathered_of_ = parent;
      }
      symmetries_->canonicalize_step<W>(bits, gathered_, sigs_[parent], op, key_out);
    } else {
      symmetries_->canonicalize(bits, key_out);
    }
    key = key_out;
  }
  tag = hash_words<W, S>(key) & 0xffffffff00000000ULL;
  return key;
}

template <std::size_t W, std::size_t S>
std::pair<std::uint32_t, bool> PackedStates::place(const std::uint64_t* bits, const std::uint64_t* key,
                                                   std::uint64_t tag, std::uint32_t parent, std::uint32_t op) {
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = static_cast<std::size_t>(tag >> (64 - log_capacity_));
  for (;; i = (i + 1) & mask) {
    const std::uint64_t slot = slots_[i];
    if (slot == 0) break;
    if ((slot & 0xffffffff00000000ULL) == tag) {
      const auto id = static_cast<std::uint32_t>(slot) - 1;
      if (same_key<W, S>(id, key)) return {id, false};
    }
  }
  // New: stored, and the table grows past 5/8 full.
  const auto id = static_cast<std::uint32_t>(size_++);
  const std::size_t words = W != 0 ? W : words_;
  std::uint64_t* stored = data_.push_back();
  for (std::size_t w = 0; w < words; ++w) stored[w] = bits[w];
  if (W != 0 ? S != 0 : symmetries_ != nullptr) {
    const std::size_t sig_words = W != 0 ? S : sig_words_;
    std::uint64_t* sig = sigs_.push_back();
    for (std::size_t w = 0; w < sig_words; ++w) sig[w] = key[words + w];
  }
  std::uint32_t* link = links_.push_back();
  link[0] = parent;
  link[1] = op;
  slots_[i] = tag | (std::uint64_t{id} + 1);
  if (size_ * 8 > slots_.size() * 5) grow();
  return {id, true};
}

template <std::size_t W, std::size_t S>
void PackedStates::stage_fixed(std::size_t k, std::uint32_t parent, std::uint32_t op) {
  std::uint64_t tag = 0;
  const std::size_t kw = W != 0 ? W + S : key_words_;
  make_key<W, S>(batch_bits_.data() + k * (W != 0 ? W : words_), parent, op, batch_keys_.data() + k * kw, tag);
  batch_tags_[k] = tag;
  __builtin_prefetch(slots_.data() + (tag >> (64 - log_capacity_)));
}

template <std::size_t W, std::size_t S>
std::pair<std::uint32_t, bool> PackedStates::insert_staged_fixed(std::size_t k, std::uint32_t parent,
                                                                 std::uint32_t op) {
  const bool keyed = W != 0 ? S != 0 : symmetries_ != nullptr;
  const std::size_t kw = W != 0 ? W + S : key_words_;
  const std::uint64_t* bits = batch_bits_.data() + k * (W != 0 ? W : words_);
  const std::uint64_t* key = keyed ? batch_keys_.data() + k * kw : bits;
  return place<W, S>(bits, key, batch_tags_[k], parent, op);
}

}  // namespace atomplan::planner
