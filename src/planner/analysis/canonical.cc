// The canonical form of a state under the object symmetries
// (ObjectSymmetries::canonicalize and its per-step forms), and the tables
// it is computed with.
#include "planner/analysis/symmetry.h"

#include <algorithm>

#include <absl/container/flat_hash_map.h>

namespace atomplan::planner {

void ObjectSymmetries::build_steps(const GroundedTask& g) {
  if (sig_words_ != 1 || lookups_.empty()) return;  // the one-word fast path only
  // Where each class fact sits: class, member, template.
  struct Place {
    std::size_t cls, member, templ;
  };
  absl::flat_hash_map<std::uint32_t, Place> place;
  for (std::size_t ci = 0; ci < classes_.size(); ++ci) {
    const Class& c = classes_[ci];
    for (std::size_t s = 0; s < c.slot.size(); ++s) {
      if (c.slot[s] >= 0) place[static_cast<std::uint32_t>(c.slot[s])] = Place{ci, s / c.templates, s % c.templates};
    }
  }
  steps_.assign(g.operators().size(), Step{});
  for (std::size_t o = 0; o < g.operators().size(); ++o) {
    const Operator& op = g.operators()[o];
    Step st;
    std::size_t cls = 0, member = 0;
    bool one = true, any = false;
    auto note = [&](std::uint32_t f, bool adds) {
      auto it = place.find(f);
      if (it == place.end()) return;
      if (any && (it->second.cls != cls || it->second.member != member)) one = false;
      any = true;
      cls = it->second.cls;
      member = it->second.member;
      (adds ? st.set : st.clear) |= std::uint64_t{1} << it->second.templ;
    };
    for (std::uint32_t f : op.add) note(f, true);
    for (std::uint32_t f : op.del) note(f, false);
    if (!any || !one) continue;
    std::size_t base = 0;
    for (std::size_t ci = 0; ci < cls; ++ci) base += classes_[ci].members.size() * classes_[ci].templates;
    st.k = static_cast<std::uint8_t>(classes_[cls].members.size());
    st.t = static_cast<std::uint8_t>(classes_[cls].templates);
    st.base = static_cast<std::uint8_t>(base);
    st.member = static_cast<std::uint8_t>(member);
    steps_[o] = st;
  }
}

namespace {

// A class of K members in one word: the members' t-bit signatures (from bit
// `base` of `gathered`), sorted largest first by a branchless network (odd-even
// transposition, unrolled), put back at the same place.
template <std::size_t K>
std::uint64_t sorted_class(std::uint64_t gathered, std::size_t base, std::size_t t, std::uint64_t mask) {
  std::uint64_t m[K];
  for (std::size_t i = 0; i < K; ++i) m[i] = (gathered >> (base + i * t)) & mask;
  for (std::size_t pass = 0; pass < K; ++pass) {
    for (std::size_t i = pass & 1; i + 1 < K; i += 2) {
      const std::uint64_t a = m[i], b = m[i + 1];
      m[i] = a > b ? a : b;
      m[i + 1] = a > b ? b : a;
    }
  }
  std::uint64_t key = 0;
  for (std::size_t i = 0; i < K; ++i) key |= m[i] << (base + i * t);
  return key;
}

// The same for any number of members (k * t <= 64): insertion sort.
std::uint64_t sorted_class(std::uint64_t gathered, std::size_t k, std::size_t base, std::size_t t,
                           std::uint64_t mask) {
  switch (k) {
    case 2: return sorted_class<2>(gathered, base, t, mask);
    case 3: return sorted_class<3>(gathered, base, t, mask);
    case 4: return sorted_class<4>(gathered, base, t, mask);
    case 5: return sorted_class<5>(gathered, base, t, mask);
    case 6: return sorted_class<6>(gathered, base, t, mask);
    case 7: return sorted_class<7>(gathered, base, t, mask);
    case 8: return sorted_class<8>(gathered, base, t, mask);
    default: break;
  }
  std::uint64_t member[64];
  for (std::size_t i = 0; i < k; ++i) {
    const std::uint64_t s = (gathered >> (base + i * t)) & mask;
    std::size_t p = i;
    for (; p > 0 && member[p - 1] < s; --p) member[p] = member[p - 1];
    member[p] = s;
  }
  std::uint64_t key = 0;
  for (std::size_t i = 0; i < k; ++i) key |= member[i] << (base + i * t);
  return key;
}

// `width` (at most 64) bits of `w` from bit `at`.
std::uint64_t get_field(const std::uint64_t* w, std::size_t at, std::size_t width) {
  const std::size_t shift = at % 64;
  std::uint64_t v = w[at / 64] >> shift;
  if (shift != 0 && shift + width > 64) v |= w[at / 64 + 1] << (64 - shift);
  return width == 64 ? v : v & ((std::uint64_t{1} << width) - 1);
}

// ORs `value` (`width` bits) into `w` from bit `at`.
void or_field(std::uint64_t* w, std::size_t at, std::size_t width, std::uint64_t value) {
  const std::size_t shift = at % 64;
  w[at / 64] |= value << shift;
  if (shift != 0 && shift + width > 64) w[at / 64 + 1] |= value >> (64 - shift);
}

// Tables beyond this many bytes are not worth their cache misses.
constexpr std::size_t kMaxTableBytes = std::size_t{1} << 20;

}  // namespace

void ObjectSymmetries::build_byte_tables() {
  // Which signature bit each state bit of a class fact sets, by state byte.
  std::map<std::uint32_t, std::vector<std::pair<unsigned, std::size_t>>> by_byte;
  std::size_t base = 0;
  for (const Class& c : classes_) {
    for (std::size_t s = 0; s < c.slot.size(); ++s) {
      const std::int32_t f = c.slot[s];
      if (f >= 0) by_byte[static_cast<std::uint32_t>(f) >> 3].emplace_back(f & 7, base + s);
    }
    base += c.slot.size();
  }
  if (by_byte.size() * 256 * sig_words_ * sizeof(std::uint64_t) > kMaxTableBytes) return;
  flat_.assign(by_byte.size() * 256 * sig_words_, 0);
  for (const auto& [byte, targets] : by_byte) {
    std::uint64_t* table = flat_.data() + lookups_.size() * 256 * sig_words_;
    lookups_.push_back(Lookup{byte >> 3, (byte & 7) * 8});
    for (unsigned v = 0; v < 256; ++v) {
      for (auto [bit, target] : targets) {
        if ((v >> bit) & 1U) table[v * sig_words_ + target / 64] |= std::uint64_t{1} << (target % 64);
      }
    }
  }
}

void ObjectSymmetries::gather_by_bits(const std::uint64_t* bits, std::uint64_t* sig) const {
  std::size_t base = 0;
  for (const Class& c : classes_) {
    for (std::size_t s = 0; s < c.slot.size(); ++s) {
      const std::int32_t f = c.slot[s];
      if (f >= 0 && ((bits[f >> 6] >> (f & 63)) & 1U)) sig[(base + s) / 64] |= std::uint64_t{1} << ((base + s) % 64);
    }
    base += c.slot.size();
  }
}

void ObjectSymmetries::gather_by_bytes(const std::uint64_t* bits, std::uint64_t* sig) const {
  const std::size_t n = sig_words_;
  const std::uint64_t* table = flat_.data();
  for (const Lookup& l : lookups_) {
    const std::uint64_t* e = table + ((bits[l.word] >> l.shift) & 0xffU) * n;
    for (std::size_t w = 0; w < n; ++w) sig[w] |= e[w];
    table += 256 * n;
  }
}

std::vector<std::vector<Handle>> ObjectSymmetries::classes() const {
  std::vector<std::vector<Handle>> r;
  for (const Class& c : classes_) r.push_back(c.members);
  return r;
}

void ObjectSymmetries::canonicalize(const std::uint64_t* bits, std::uint64_t* out) const {
  const std::size_t words = words_;  // a local: `out` may alias members of type std::size_t
  const std::uint64_t* outside = outside_.data();
  for (std::size_t w = 0; w < words; ++w) out[w] = bits[w] & outside[w];
  if (sig_words_ == 1 && !lookups_.empty()) {  // the usual case, in registers
    std::uint64_t gathered = 0;
    const std::uint64_t* table = flat_.data();
    for (const Lookup& l : lookups_) {
      gathered |= table[(bits[l.word] >> l.shift) & 0xffU];
      table += 256;
    }
    std::uint64_t key = 0;
    std::size_t base = 0;
    for (const Class& c : classes_) {  // k * t <= 64 bits
      const std::size_t k = c.members.size();
      const std::size_t t = c.templates;
      const std::uint64_t mask = t == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << t) - 1;
      key |= sorted_class(gathered, k, base, t, mask);
      base += k * t;
    }
    out[words] = key;
    return;
  }
  // Every member's signature, member after member, class after class ...
  // Work space of this thread (the object is shared between searches).
  thread_local std::vector<std::uint64_t> sig, members;
  sig.resize(sig_words_);
  std::uint64_t* gathered = sig.data();
  std::fill(gathered, gathered + sig_words_, 0);
  if (lookups_.empty()) {
    gather_by_bits(bits, gathered);
  } else {
    gather_by_bytes(bits, gathered);
  }
  // ... then, per class, the signatures sorted (largest first).
  std::uint64_t* key = out + words_;
  std::fill(key, key + sig_words_, 0);
  std::vector<std::uint64_t>& member = members;
  std::size_t base = 0;
  for (const Class& c : classes_) {
    const std::size_t k = c.members.size();
    const std::size_t t = c.templates;
    member.resize(k);
    for (std::size_t i = 0; i < k; ++i) member[i] = get_field(gathered, base + i * t, t);
    if (k <= 16) {
      for (std::size_t i = 1; i < k; ++i) {
        const std::uint64_t s = member[i];
        std::size_t p = i;
        for (; p > 0 && member[p - 1] < s; --p) member[p] = member[p - 1];
        member[p] = s;
      }
    } else {
      std::sort(member.begin(), member.end(), std::greater<>());
    }
    for (std::size_t i = 0; i < k; ++i) or_field(key, base + i * t, t, member[i]);
    base += k * t;
  }
}

}  // namespace atomplan::planner
