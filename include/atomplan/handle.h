// Handle: the name of an atom inside one family of AtomSpaces.
//
// A Handle is a 32-bit index into the AtomTable that a root AtomSpace and all
// its child frames share: cheap to copy, hash and compare. Two handles of the
// same table are equal exactly when the atoms have the same content.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace atomplan::atomspace {

struct Handle {
  static constexpr std::uint32_t kUndefined = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t id = kUndefined;

  constexpr Handle() = default;
  constexpr explicit Handle(std::uint32_t i) : id(i) {}
  constexpr bool valid() const { return id != kUndefined; }
  constexpr explicit operator bool() const { return valid(); }
  friend constexpr bool operator==(Handle a, Handle b) = default;
  friend constexpr auto operator<=>(Handle a, Handle b) = default;
  template <typename H>
  friend H AbslHashValue(H h, Handle x) {
    return H::combine(std::move(h), x.id);
  }
};

}  // namespace atomplan::atomspace

template <>
struct std::hash<atomplan::atomspace::Handle> {
  std::size_t operator()(atomplan::atomspace::Handle h) const noexcept { return h.id; }
};
