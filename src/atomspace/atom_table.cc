#include "atomspace/atom_table.h"

#include <algorithm>
#include <stdexcept>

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

AtomTable::AtomTable()
    : by_type_(TypeRegistry::instance().size()), index_(0, Hash{this}, Eq{this}) {}

std::uint64_t AtomTable::hash_of(const NodeKey& k) const { return mix(k.type, hash_bytes(k.name)); }

std::uint64_t AtomTable::hash_of(const LinkKey& k) const {
  std::uint64_t h = mix(0x51ed27ULL, k.type);
  for (Handle o : k.out) h = mix(h, o.id);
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
  hashes_.push_back(hash);
  in_head_.push_back(kNoSlot);
  in_tail_.push_back(kNoSlot);
  in_count_.push_back(0);
  by_type_[r.type].push_back(h);
  index_.insert(h.id);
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
  return append(r, hash);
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
  // Copy first: `outgoing` may point into out_ itself.
  std::vector<Handle> copy(outgoing.begin(), outgoing.end());
  Handle h = append(r, hash);
  for (std::size_t i = 0; i < copy.size(); ++i) {
    Handle target = copy[i];
    out_.push_back(target);
    slot_owner_.push_back(h.id);
    slot_next_.push_back(kNoSlot);
    // An atom that occurs twice in one link gets that link in its incoming set once.
    if (std::find(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(i), target) !=
        copy.begin() + static_cast<std::ptrdiff_t>(i)) {
      continue;
    }
    auto slot = static_cast<std::uint32_t>(out_.size() - 1);
    if (in_tail_[target.id] == kNoSlot) {
      in_head_[target.id] = slot;
    } else {
      slot_next_[in_tail_[target.id]] = slot;
    }
    in_tail_[target.id] = slot;
    ++in_count_[target.id];
  }
  return h;
}

int AtomTable::compare(Handle a, Handle b) const {
  if (a == b) return 0;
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
  std::size_t bytes = records_.capacity() * sizeof(Record) + hashes_.capacity() * sizeof(std::uint64_t) +
                      arena_.capacity() + out_.capacity() * sizeof(Handle) +
                      (slot_owner_.capacity() + slot_next_.capacity()) * sizeof(std::uint32_t) +
                      (in_head_.capacity() + in_tail_.capacity() + in_count_.capacity()) * sizeof(std::uint32_t) +
                      index_.capacity() * (sizeof(std::uint32_t) + 1);
  for (const auto& v : by_type_) bytes += v.capacity() * sizeof(Handle);
  return bytes;
}

}  // namespace atomplan::atomspace
