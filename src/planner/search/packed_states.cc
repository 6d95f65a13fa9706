#include "planner/search/packed_states.h"

#include <algorithm>

namespace atomplan::planner {

PackedStates::PackedStates(std::size_t words, const ObjectSymmetries* symmetries)
    : words_(words),
      symmetries_(symmetries != nullptr && !symmetries->empty() ? symmetries : nullptr),
      key_words_(symmetries_ ? symmetries_->key_words() : words),
      sig_words_(key_words_ - words),
      outside_(symmetries_ ? symmetries_->outside() : nullptr),
      data_(words),
      sigs_(std::max<std::size_t>(sig_words_, 1)),
      links_(2),
      scratch_(words),
      key_scratch_(key_words_),
      slots_(std::size_t{1} << 10, 0),
      log_capacity_(10) {}


std::size_t PackedStates::bytes() const {
  return data_.bytes() + (symmetries_ ? sigs_.bytes() : 0) + links_.bytes() + slots_.capacity() * sizeof(std::uint64_t);
}


void PackedStates::grow() {
  const unsigned log = log_capacity_ + 1;
  std::vector<std::uint64_t> bigger(std::size_t{1} << log, 0);
  const std::size_t mask = bigger.size() - 1;
  for (std::uint64_t slot : slots_) {
    if (slot == 0) continue;
    std::size_t i = static_cast<std::size_t>(slot >> (64 - log));
    while (bigger[i] != 0) i = (i + 1) & mask;
    bigger[i] = slot;
  }
  slots_.swap(bigger);
  log_capacity_ = log;
}



std::pair<std::uint32_t, bool> PackedStates::insert(std::uint32_t parent, std::uint32_t op) {
  std::uint64_t tag = 0;
  const std::uint64_t* key = make_key<0, 0>(scratch_.data(), parent, op, key_scratch_.data(), tag);
  return place<0, 0>(scratch_.data(), key, tag, parent, op);
}

void PackedStates::begin_batch(std::size_t n) {
  if (batch_tags_.size() < n) {
    batch_bits_.resize(n * words_);
    batch_keys_.resize(n * key_words_);
    batch_tags_.resize(n);
  }
}


void PackedStates::fetch_staged(std::size_t k) const {
  const std::uint64_t tag = batch_tags_[k];
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = static_cast<std::size_t>(tag >> (64 - log_capacity_));; i = (i + 1) & mask) {
    const std::uint64_t slot = slots_[i];
    if (slot == 0) return;
    if ((slot & 0xffffffff00000000ULL) == tag) {
      __builtin_prefetch(data_[static_cast<std::uint32_t>(slot) - 1]);
      return;
    }
  }
}


void PackedStates::stage(std::size_t k, std::uint32_t parent, std::uint32_t op) { stage_fixed<0, 0>(k, parent, op); }

std::pair<std::uint32_t, bool> PackedStates::insert_staged(std::size_t k, std::uint32_t parent, std::uint32_t op) {
  return insert_staged_fixed<0, 0>(k, parent, op);
}

std::vector<Transition> PackedStates::path(std::uint32_t id, const GroundedTask& g) const {
  std::vector<Transition> plan;
  for (std::uint32_t s = id; s != 0; s = parent(s)) {
    const Operator& o = g.operators()[op(s)];
    plan.push_back(Transition{o.action, o.values});
  }
  std::reverse(plan.begin(), plan.end());
  return plan;
}

}  // namespace atomplan::planner
