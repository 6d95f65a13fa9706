#include "planner/task/task_atoms.h"

#include <algorithm>
#include <charconv>

namespace atomplan::planner {

namespace types = atomspace::types;
using atomspace::AtomSpace;
using atomspace::AtomView;
using atomspace::Handle;

bool number_of(const AtomSpace& kb, Handle h, double& out) {
  const std::string_view s = kb.name(h);
  auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

bool has_shape(const AtomView& v, Handle templ, Handle atom) {
  if (templ == atom) return true;
  atomspace::Type tt = v.type(templ);
  if (tt == types::kVariableNode) return true;
  if (v.is_node(templ) || v.is_node(atom) || tt != v.type(atom)) return false;
  auto a = v.outgoing(templ);
  auto b = v.outgoing(atom);
  if (a.size() != b.size()) return false;
  if (atomspace::TypeRegistry::instance().is_unordered(tt)) {
    // Good enough for facts: every template member fits some atom member.
    return std::all_of(a.begin(), a.end(), [&](Handle x) {
      return std::any_of(b.begin(), b.end(), [&](Handle y) { return has_shape(v, x, y); });
    });
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!has_shape(v, a[i], b[i])) return false;
  }
  return true;
}

std::vector<Handle> declared(const AtomSpace& kb, const std::vector<Handle>& facts, std::string_view kind) {
  std::vector<Handle> r;
  for (Handle f : facts) {
    if (kb.type(f) != types::kEvaluationLink) continue;
    auto out = kb.outgoing(f);
    if (out.size() == 2 && kb.type(out[0]) == types::kPredicateNode && kb.name(out[0]) == kind &&
        kb.type(out[1]) == types::kPredicateNode) {
      r.push_back(out[1]);
    }
  }
  return r;
}

std::vector<std::pair<Handle, Handle>> declared_pairs(const AtomSpace& kb, const std::vector<Handle>& atoms,
                                                      std::string_view kind) {
  std::vector<std::pair<Handle, Handle>> r;
  for (Handle f : atoms) {
    if (kb.type(f) != types::kEvaluationLink) continue;
    auto out = kb.outgoing(f);
    if (out.size() != 2 || kb.type(out[0]) != types::kPredicateNode || kb.name(out[0]) != kind) continue;
    if (kb.type(out[1]) != types::kListLink || kb.outgoing(out[1]).size() != 2) continue;
    r.emplace_back(kb.outgoing(out[1])[0], kb.outgoing(out[1])[1]);
  }
  return r;
}

bool binary_fact(const AtomView& v, Handle f, Handle pred, Handle& a, Handle& b) {
  if (v.type(f) != types::kEvaluationLink) return false;
  auto out = v.outgoing(f);
  if (out.size() != 2 || out[0] != pred || v.type(out[1]) != types::kListLink || v.outgoing(out[1]).size() != 2) {
    return false;
  }
  a = v.outgoing(out[1])[0];
  b = v.outgoing(out[1])[1];
  return true;
}

}  // namespace atomplan::planner
