#include "atomspace/atomspace.h"

#include <algorithm>

#include <absl/container/flat_hash_set.h>
#include <absl/container/inlined_vector.h>

namespace atomplan::atomspace {

// ---------------------------------------------------------------- AtomView

std::vector<Handle> AtomView::incoming(Handle h) const {
  std::vector<Handle> r;
  for_each_incoming(h, [&](Handle l) { r.push_back(l); });
  return r;
}

std::vector<Handle> AtomView::incoming_by_type(Handle h, Type t) const {
  std::vector<Handle> r;
  for_each_incoming(h, [&](Handle l) {
    if (type(l) == t) r.push_back(l);
  });
  return r;
}

std::vector<Handle> AtomView::of_type(Type t, bool subtypes) const {
  std::vector<Handle> r;
  const auto& reg = TypeRegistry::instance();
  for (std::size_t s = 0; s < reg.size(); ++s) {
    auto st = static_cast<Type>(s);
    if (st == t || (subtypes && reg.is_a(st, t))) for_each_of_type(st, [&](Handle h) { r.push_back(h); });
  }
  std::sort(r.begin(), r.end());
  return r;
}

Handle AtomView::find_node(Type type, std::string_view name) const {
  Handle h = table_->find_node(type, name);
  return h && contains(h) ? h : Handle();
}

Handle AtomView::find_link(Type type, std::vector<Handle> outgoing) const {
  // A member that is no atom: no such link (and nothing to hash).
  for (Handle h : outgoing) {
    if (!h || h.id >= table_->size()) return Handle();
  }
  canonicalize(type, outgoing);
  Handle h = table_->find_link(type, outgoing);
  return h && contains(h) ? h : Handle();
}

void AtomView::canonicalize(Type type, std::span<Handle> out) const {
  if (!TypeRegistry::instance().is_unordered(type)) return;
  if (out.size() <= 16) {
    std::sort(out.begin(), out.end(), [&](Handle a, Handle b) { return table_->compare(a, b) < 0; });
    return;
  }
  // Wide links (e.g. a query's SetLink of results): sort on the content
  // hashes gathered once, not fetched at every comparison.
  std::vector<std::pair<std::uint64_t, Handle>> keyed;
  keyed.reserve(out.size());
  for (Handle h : out) keyed.emplace_back(table_->content_hash(h), h);
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return table_->compare(a.second, b.second) < 0;
  });
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = keyed[i].second;
}

// ---------------------------------------------------------------- AtomSpace

AtomSpace::AtomSpace() : AtomView(std::make_shared<AtomTable>()) { bits_[0] = &member_bits_; }

AtomSpace::AtomSpace(FrameTag, std::shared_ptr<const AtomSpace> parent)
    : AtomView(parent->table_), parent_(std::move(parent)) {}

std::shared_ptr<AtomSpace> AtomSpace::make_frame(std::shared_ptr<const AtomSpace> parent) {
  return std::make_shared<AtomSpace>(FrameTag{}, std::move(parent));
}

bool AtomSpace::contains_slow(Handle h) const {
  for (const AtomSpace* s = this; s != nullptr; s = s->parent_.get()) {
    if (s->parent_ == nullptr) {
      std::size_t w = h.id / 64;
      return w < s->member_bits_.size() && ((s->member_bits_[w] >> (h.id % 64)) & 1U);
    }
    if (!s->hidden_.empty() && s->hidden_.contains(h)) return false;
    if (!s->added_.empty() && s->added_.contains(h)) return true;
  }
  return false;
}

void AtomSpace::insert_member(Handle h) {
  if (parent_ == nullptr) {
    std::size_t w = h.id / 64;
    if (w >= member_bits_.size()) member_bits_.resize(std::max(w + 1, member_bits_.size() * 2), 0);
    std::uint64_t bit = std::uint64_t{1} << (h.id % 64);
    if (!(member_bits_[w] & bit)) {
      member_bits_[w] |= bit;
      ++member_count_;
    }
    return;
  }
  if (hidden_.erase(h) > 0 && parent_->contains(h)) return;
  if (!parent_->contains(h)) added_.insert(h);
}

void AtomSpace::erase_member(Handle h) {
  tvs_.erase(h);
  values_.erase(h);
  if (parent_ == nullptr) {
    member_bits_[h.id / 64] &= ~(std::uint64_t{1} << (h.id % 64));
    --member_count_;
    return;
  }
  added_.erase(h);
  if (parent_->contains(h)) hidden_.insert(h);
}

Handle AtomSpace::add(Handle h) {
  if (contains(h)) return h;
  if (!table_->is_node(h)) {
    for (Handle o : table_->outgoing(h)) add(o);
  }
  insert_member(h);
  return h;
}

Handle AtomSpace::add_node(Type type, std::string_view name) {
  Handle h = table_->intern_node(type, name);
  if (!contains(h)) insert_member(h);
  return h;
}

Handle AtomSpace::add_link(Type type, std::span<const Handle> given) {
  for (Handle o : given) {
    if (!o.valid() || o.id >= table_->size()) throw AtomSpaceError("add_link: an outgoing atom is undefined");
  }
  if (TypeRegistry::instance().is_node(type) || type == types::kAtom || type == types::kLink) {
    throw AtomSpaceError("add_link: " + type_name(type) + " is not a link type");
  }
  absl::InlinedVector<Handle, 8> sorted;
  std::span<const Handle> outgoing = given;
  if (TypeRegistry::instance().is_unordered(type)) {
    sorted.assign(given.begin(), given.end());
    canonicalize(type, sorted);
    outgoing = sorted;
  }
  for (Handle o : outgoing) add(o);
  if (type == types::kDeleteLink) {
    bool closed = std::none_of(outgoing.begin(), outgoing.end(), [&](Handle o) { return table_->has_variables(o); });
    if (closed) {
      for (Handle o : outgoing) remove(o, true);
      return Handle();
    }
  }
  Handle h = table_->intern_link(type, outgoing);
  if (contains(h)) return h;
  if (type == types::kDefineLink) {
    if (outgoing.size() != 2) throw AtomSpaceError("DefineLink needs a name and a definition");
    Handle old = definition(outgoing[0]);
    if (old && old != outgoing[1]) {
      throw AtomSpaceError("DefineLink: " + type_name(table_->type(outgoing[0])) + " \"" +
                           std::string(table_->name(outgoing[0])) + "\" is already defined");
    }
    if (refers_to(outgoing[1], outgoing[0])) {
      throw AtomSpaceError("definition cycle: " + type_name(table_->type(outgoing[0])) + " \"" +
                           std::string(table_->name(outgoing[0])) + "\" is defined through itself");
    }
  }
  insert_member(h);
  if (type == types::kStateLink) apply_unique_link_rules(type, h);
  return h;
}

Handle AtomSpace::add_pending_delete(Handle target) {
  add(target);
  std::vector<Handle> out{target};
  Handle h = table_->intern_link(types::kDeleteLink, out);
  if (!contains(h)) insert_member(h);
  return h;
}

void AtomSpace::apply_unique_link_rules(Type type, Handle h) {
  auto out = table_->outgoing(h);
  if (out.size() != 2 || table_->has_variables(h)) return;
  Handle key = out[0];
  std::vector<Handle> stale;
  for_each_incoming(key, [&](Handle l) {
    if (l != h && table_->type(l) == type && table_->outgoing(l)[0] == key && !table_->has_variables(l)) {
      stale.push_back(l);
    }
  });
  for (Handle l : stale) remove(l, true);
}

bool AtomSpace::remove(Handle h, bool recursive) {
  if (!contains(h)) return false;
  std::vector<Handle> in = incoming(h);
  if (!in.empty()) {
    if (!recursive) return false;
    for (Handle l : in) remove(l, true);
  }
  erase_member(h);
  return true;
}

TruthValue AtomSpace::tv(Handle h) const {
  for (const AtomSpace* s = this; s != nullptr; s = s->parent_.get()) {
    auto it = s->tvs_.find(h);
    if (it != s->tvs_.end()) return it->second;
  }
  return TruthValue::default_tv();
}

void AtomSpace::set_tv(Handle h, TruthValue tv) {
  add(h);
  if (tv.is_default() && parent_ == nullptr) {
    tvs_.erase(h);
  } else {
    tvs_[h] = tv;
  }
}

void AtomSpace::set_value(Handle h, Handle key, Value v) {
  if (v.kind != Value::Kind::kNone && !v.storable()) throw AtomSpaceError("only a LinkValue, FloatValue, StringValue or truth value can be kept on an atom");
  add(h);
  add(key);
  if (v.kind == Value::Kind::kLinkValue) {
    for (Handle m : v.items) add(m);
  }
  auto& kv = values_[h];
  for (auto& [k, old] : kv) {
    if (k == key) {
      old = std::move(v);
      return;
    }
  }
  kv.emplace_back(key, std::move(v));
}

Value AtomSpace::value(Handle h, Handle key) const {
  if (!contains(h)) return Value::none();
  for (const AtomSpace* s = this; s != nullptr; s = s->parent_.get()) {
    auto it = s->values_.find(h);
    if (it == s->values_.end()) continue;
    for (const auto& [k, v] : it->second) {
      if (k == key) return v;
    }
  }
  return Value::none();
}

std::vector<Handle> AtomSpace::keys(Handle h) const {
  std::vector<Handle> r;
  if (!contains(h)) return r;
  std::vector<const AtomSpace*> chain;
  for (const AtomSpace* s = this; s != nullptr; s = s->parent_.get()) chain.push_back(s);
  for (auto s = chain.rbegin(); s != chain.rend(); ++s) {
    auto it = (*s)->values_.find(h);
    if (it == (*s)->values_.end()) continue;
    for (const auto& [k, v] : it->second) {
      if (std::find(r.begin(), r.end(), k) == r.end()) r.push_back(k);
    }
  }
  // A key whose nearest value is kNone was removed.
  std::erase_if(r, [&](Handle k) { return value(h, k).kind == Value::Kind::kNone; });
  return r;
}

std::size_t AtomSpace::size() const {
  if (parent_ == nullptr) return member_count_;
  return parent_->size() + added_.size() - hidden_.size();
}

std::vector<Handle> AtomSpace::atoms() const {
  std::vector<Handle> r;
  for (std::uint32_t i = 0; i < table_->size(); ++i) {
    if (contains(Handle(i))) r.emplace_back(i);
  }
  return r;
}

bool AtomSpace::refers_to(Handle body, Handle name) const {
  // Iterative, over the body and the definitions of the names it holds.
  std::vector<Handle> stack{body};
  absl::flat_hash_set<Handle> seen;
  while (!stack.empty()) {
    Handle h = stack.back();
    stack.pop_back();
    if (h == name) return true;
    if (!seen.insert(h).second) continue;
    if (table_->is_node(h)) {
      if (Handle def = definition(h)) stack.push_back(def);
    } else {
      for (Handle o : table_->outgoing(h)) stack.push_back(o);
    }
  }
  return false;
}

Handle AtomSpace::definition(Handle name) const {
  Handle def;
  for_each_incoming(name, [&](Handle l) {
    if (!def && table_->type(l) == types::kDefineLink && table_->outgoing(l)[0] == name) def = table_->outgoing(l)[1];
  });
  return def;
}

}  // namespace atomplan::atomspace
