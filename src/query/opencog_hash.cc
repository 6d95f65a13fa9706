#include "query/opencog_hash.h"

#include <algorithm>
#include <functional>
#include <string_view>
#include <vector>

#include "atomspace/types.h"

namespace atomplan::query {
namespace {

std::uint64_t string_hash(std::string_view s) { return std::hash<std::string_view>{}(s); }

constexpr std::uint64_t kTopBit = std::uint64_t{1} << 63;

}  // namespace

std::uint64_t OpenCogOrder::hash(atomspace::Handle h) {
  if (auto it = hashes_.find(h); it != hashes_.end()) return it->second;
  const std::uint64_t type_hash = string_hash(atomspace::TypeRegistry::instance().name(v_.type(h)));
  std::uint64_t hsh = 0;
  if (v_.is_node(h)) {
    hsh = string_hash(v_.name(h));
    hsh += (hsh << 5) + ((std::uint64_t{1} << 43) - 369) * type_hash;
    hsh &= ~kTopBit;  // a node's hash never has the top bit, a link's always
  } else {
    std::vector<atomspace::Handle> out(v_.outgoing(h).begin(), v_.outgoing(h).end());
    if (atomspace::TypeRegistry::instance().is_unordered(v_.type(h))) {
      std::sort(out.begin(), out.end(), [&](atomspace::Handle a, atomspace::Handle b) { return less(a, b); });
    }
    hsh = ((std::uint64_t{1} << 44) - 377) * type_hash;
    for (atomspace::Handle o : out) {
      hsh += (hsh << 5) ^ (353 * hash(o));
      // murmur64's finaliser, as OpenCog mixes each step
      hsh ^= hsh >> 33;
      hsh *= 0xff51afd7ed558ccdULL;
      hsh ^= hsh >> 33;
      hsh *= 0xc4ceb9fe1a85ec53ULL;
      hsh ^= hsh >> 33;
    }
    hsh |= kTopBit;
  }
  if (hsh == ~std::uint64_t{0}) hsh -= 1;  // OpenCog's INVALID_HASH is never a hash
  hashes_.emplace(h, hsh);
  return hsh;
}

bool OpenCogOrder::less(atomspace::Handle a, atomspace::Handle b) {
  if (a == b) return false;
  const std::uint64_t ha = hash(a), hb = hash(b);
  if (ha != hb) return ha < hb;
  if (v_.type(a) != v_.type(b)) return v_.type(a) < v_.type(b);
  if (v_.is_node(a)) return v_.name(a) < v_.name(b);
  auto oa = v_.outgoing(a), ob = v_.outgoing(b);
  if (oa.size() != ob.size()) return oa.size() < ob.size();
  for (std::size_t i = 0; i < oa.size(); ++i) {
    if (oa[i] != ob[i]) return less(oa[i], ob[i]);
  }
  return false;
}

}  // namespace atomplan::query
