#include "atomspace/atom_table.h"

#include <algorithm>
#include <stdexcept>

#include <absl/container/flat_hash_set.h>

namespace atomplan::atomspace {
namespace {

constexpr std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdULL;
  return h ^ (h >> 32);
}

std::uint64_t hash_bytes(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

AtomTable::AtomTable() : index_(0, Hash{this}, Eq{this}) {}

void AtomTable::build_type_index() const {
  std::lock_guard<std::mutex> hold(by_type_lock_);
  if (by_type_built_.load(std::memory_order_relaxed)) return;  // another thread built it
  by_type_.assign(TypeRegistry::instance().size(), {});
  for (std::uint32_t i = 0; i < records_.size(); ++i) by_type_[records_[i].type].emplace_back(i);
  by_type_built_.store(true, std::memory_order_release);
}

std::uint64_t AtomTable::hash_of(const NodeKey& k) const { return mix(k.type, hash_bytes(k.name)); }

std::uint64_t AtomTable::hash_of(const LinkKey& k) const {
  std::uint64_t h = mix(0x51ed27ULL, k.type);
  for (Handle o : k.out) h = mix(h, chash_[o.id]);
  return h;
}

bool AtomTable::Eq::operator()(std::uint32_t a, const NodeKey& k) const {
  const Record& r = t->records_[a];
  return r.is_node && r.type == k.type && t->name(Handle(a)) == k.name;
}

bool AtomTable::Eq::operator()(std::uint32_t a, const LinkKey& k) const {
  const Record& r = t->records_[a];
  if (r.is_node || r.type != k.type || r.count != k.out.size()) return false;
  auto out = t->outgoing(Handle(a));
  return std::equal(out.begin(), out.end(), k.out.begin());
}

Handle AtomTable::find_node(Type type, std::string_view name) const {
  auto it = index_.find(NodeKey{type, name});
  return it == index_.end() ? Handle() : Handle(*it);
}

Handle AtomTable::find_link(Type type, std::span<const Handle> outgoing) const {
  auto it = index_.find(LinkKey{type, outgoing});
  return it == index_.end() ? Handle() : Handle(*it);
}

Handle AtomTable::append(Record r, std::uint64_t hash) {
  if (records_.size() >= Handle::kUndefined - 1) throw std::length_error("AtomTable: too many atoms");
  Handle h(static_cast<std::uint32_t>(records_.size()));
  records_.push_back(r);
  in_head_.push_back(kNoSlot);
  in_count_.push_back(0);
  chash_.push_back(hash);
  if (by_type_built_.load(std::memory_order_relaxed)) by_type_[r.type].push_back(h);
  return h;
}

Handle AtomTable::intern_node(Type type, std::string_view name) {
  NodeKey key{type, name};
  std::uint64_t hash = hash_of(key);
  auto it = index_.find(key, hash);
  if (it != index_.end()) return Handle(*it);
  if (arena_.size() + name.size() >= 0xffffffffULL) throw std::length_error("AtomTable: names too long");
  Record r{type, true, type == types::kVariableNode || type == types::kGlobNode,
           static_cast<std::uint32_t>(arena_.size()), static_cast<std::uint32_t>(name.size())};
  arena_.append(name);
  Handle h = append(r, hash);
  index_.insert(h.id);
  return h;
}

Handle AtomTable::intern_link(Type type, std::span<const Handle> outgoing) {
  LinkKey key{type, outgoing};
  std::uint64_t hash = hash_of(key);
  auto it = index_.find(key, hash);
  if (it != index_.end()) return Handle(*it);
  if (out_.size() + outgoing.size() >= kNoSlot) throw std::length_error("AtomTable: too many links");
  bool vars = false;
  for (Handle o : outgoing) vars = vars || records_[o.id].has_vars;
  auto first = static_cast<std::uint32_t>(out_.size());
  Record r{type, false, vars, first, static_cast<std::uint32_t>(outgoing.size())};
  // `outgoing` may point into out_ itself, which the push_backs below may move.
  std::vector<Handle> alias_copy;
  if (!outgoing.empty() && outgoing.data() >= out_.data() && outgoing.data() < out_.data() + out_.size()) {
    alias_copy.assign(outgoing.begin(), outgoing.end());
    outgoing = alias_copy;
  }
  const std::span<const Handle> copy = outgoing;
  Handle h = append(r, hash);
  // An atom that occurs twice in one link gets that link in its incoming set once.
  absl::flat_hash_set<Handle> seen;  // only for wide links; short ones are scanned
  for (std::size_t i = 0; i < copy.size(); ++i) {
    Handle target = copy[i];
    out_.push_back(target);
    slot_owner_.push_back(h.id);
    slot_next_.push_back(kNoSlot);
    bool repeat = copy.size() <= 16 ? std::find(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(i), target) !=
                                          copy.begin() + static_cast<std::ptrdiff_t>(i)
                                    : !seen.insert(target).second;
    if (repeat) continue;
    // Newest first: prepending keeps a chain that is being walked unchanged.
    auto slot = static_cast<std::uint32_t>(out_.size() - 1);
    slot_next_[slot] = in_head_[target.id];
    in_head_[target.id] = slot;
    ++in_count_[target.id];
  }
  index_.insert(h.id);  // after the outgoing set is stored: the hash reads it
  return h;
}

int AtomTable::compare(Handle a, Handle b) const {
  if (a == b) return 0;
  if (chash_[a.id] != chash_[b.id]) return chash_[a.id] < chash_[b.id] ? -1 : 1;
  const Record& ra = records_[a.id];
  const Record& rb = records_[b.id];
  if (ra.type != rb.type) return ra.type < rb.type ? -1 : 1;
  if (ra.is_node) {
    int c = name(a).compare(name(b));
    return c < 0 ? -1 : (c > 0 ? 1 : 0);
  }
  if (ra.count != rb.count) return ra.count < rb.count ? -1 : 1;
  auto oa = outgoing(a);
  auto ob = outgoing(b);
  for (std::size_t i = 0; i < oa.size(); ++i) {
    int c = compare(oa[i], ob[i]);
    if (c != 0) return c;
  }
  return 0;
}

std::size_t AtomTable::bytes_used() const {
  std::size_t bytes = records_.capacity() * sizeof(Record) + chash_.capacity() * sizeof(std::uint64_t) +
                      arena_.capacity() + out_.capacity() * sizeof(Handle) +
                      (slot_owner_.capacity() + slot_next_.capacity()) * sizeof(std::uint32_t) +
                      (in_head_.capacity() + in_count_.capacity()) * sizeof(std::uint32_t) +
                      index_.capacity() * (sizeof(std::uint32_t) + 1);
  for (const auto& v : by_type_) bytes += v.capacity() * sizeof(Handle);
  return bytes;
}

}  // namespace atomplan::atomspace
