#include "planner/symmetry.h"

#include <algorithm>
#include <map>
#include <numeric>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "atomese/writer.h"

namespace atomplan::planner {
namespace {

// The nodes inside an atom.
void nodes_of(const AtomSpace& kb, Handle h, absl::flat_hash_set<Handle>& out) {
  if (kb.is_node(h)) {
    out.insert(h);
    return;
  }
  for (Handle o : kb.outgoing(h)) nodes_of(kb, o, out);
}

// The atom written with `x` replaced by a placeholder: a template key.
std::string template_of(const AtomSpace& kb, Handle h, Handle x) {
  if (h == x) return "<>";
  if (kb.is_node(h)) return atomese::write_compact(kb, h);
  std::string s = "(" + atomspace::type_name(kb.type(h));
  for (Handle o : kb.outgoing(h)) s += " " + template_of(kb, o, x);
  return s + ")";
}

}  // namespace

ObjectSymmetries ObjectSymmetries::find(const Task& task, const GroundedTask& g) {
  ObjectSymmetries sym;
  sym.words_ = g.words();
  const AtomSpace& kb = *task.kb;

  // Candidates: nodes of facts that the goal and the actions do not name.
  absl::flat_hash_set<Handle> named;
  nodes_of(kb, task.goal_atom, named);
  for (const Action& a : task.actions) nodes_of(kb, a.query, named);
  // Kinds (the targets of InheritanceLinks: "object", a PDDL type) are not
  // objects: they relate every member of a class.
  for (Handle f : task.static_facts) {
    if (kb.type(f) == atomspace::types::kInheritanceLink && kb.outgoing(f).size() == 2) named.insert(kb.outgoing(f)[1]);
  }
  std::vector<Handle> facts = task.static_facts;
  for (std::uint32_t f = 0; f < g.num_facts(); ++f) facts.push_back(g.fact(f));
  absl::flat_hash_set<Handle> candidates, entangled;
  for (Handle f : facts) {
    absl::flat_hash_set<Handle> ns;
    nodes_of(kb, f, ns);
    std::vector<Handle> here;
    for (Handle n : ns) {
      if (!named.contains(n)) here.push_back(n);
    }
    for (Handle n : here) candidates.insert(n);
    if (here.size() > 1) entangled.insert(here.begin(), here.end());
  }
  // Group by static signature.
  std::map<std::vector<std::string>, std::vector<Handle>> by_signature;
  std::vector<Handle> sorted(candidates.begin(), candidates.end());
  std::sort(sorted.begin(), sorted.end());
  for (Handle c : sorted) {
    if (entangled.contains(c)) continue;
    std::vector<std::string> sig;
    absl::flat_hash_set<Handle> ns;
    for (Handle f : task.static_facts) {
      ns.clear();
      nodes_of(kb, f, ns);
      if (ns.contains(c)) sig.push_back(template_of(kb, f, c));
    }
    std::sort(sig.begin(), sig.end());
    sig.push_back("type " + std::to_string(kb.type(c)));
    by_signature[sig].push_back(c);
  }
  for (auto& [sig, members] : by_signature) {
    if (members.size() < 2) continue;
    Class cl;
    cl.members = members;
    std::map<std::string, std::size_t> templ;
    std::vector<std::vector<std::pair<std::size_t, std::uint32_t>>> per_member(members.size());
    absl::flat_hash_set<Handle> ns;
    for (std::uint32_t f = 0; f < g.num_facts(); ++f) {
      ns.clear();
      nodes_of(kb, g.fact(f), ns);
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (!ns.contains(members[i])) continue;
        auto [it, fresh] = templ.try_emplace(template_of(kb, g.fact(f), members[i]), templ.size());
        per_member[i].emplace_back(it->second, f);
      }
    }
    cl.templates = templ.size();
    // Nothing to reorder if no state fact is about the class; signatures are
    // 64-bit masks, so wider classes are left alone.
    if (cl.templates == 0 || cl.templates > 64) continue;
    cl.slot.assign(members.size(), std::vector<std::int32_t>(cl.templates, -1));
    cl.present.assign(members.size(), 0);
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (auto [j, f] : per_member[i]) {
        cl.slot[i][j] = static_cast<std::int32_t>(f);
        cl.present[i] |= std::uint64_t{1} << j;
      }
    }
    sym.classes_.push_back(std::move(cl));
  }
  return sym;
}

std::vector<std::vector<Handle>> ObjectSymmetries::classes() const {
  std::vector<std::vector<Handle>> r;
  for (const Class& c : classes_) r.push_back(c.members);
  return r;
}

void ObjectSymmetries::canonicalize(const std::uint64_t* bits, std::uint64_t* out) const {
  auto test = [&](std::int32_t f) { return f >= 0 && ((bits[f / 64] >> (f % 64)) & 1U); };
  std::copy(bits, bits + words_, out);
  std::vector<std::uint64_t>& sig = sig_;
  std::vector<std::uint32_t>& order = order_;
  for (const Class& c : classes_) {
    const std::size_t k = c.members.size();
    sig.assign(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = 0; j < c.templates; ++j) {
        if (test(c.slot[i][j])) sig[i] |= std::uint64_t{1} << j;
      }
    }
    order.resize(k);
    std::iota(order.begin(), order.end(), 0U);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return sig[a] != sig[b] ? sig[a] > sig[b] : a < b;
    });
    // Member order[i]'s facts move to member i; keep the class as it is if
    // some moved fact does not exist.
    bool representable = true;
    for (std::size_t i = 0; i < k && representable; ++i) representable = (sig[order[i]] & ~c.present[i]) == 0;
    if (!representable) continue;
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = 0; j < c.templates; ++j) {
        std::int32_t f = c.slot[i][j];
        if (f < 0) continue;
        std::uint64_t bit = std::uint64_t{1} << (f % 64);
        if ((sig[order[i]] >> j) & 1U) {
          out[f / 64] |= bit;
        } else {
          out[f / 64] &= ~bit;
        }
      }
    }
  }
}

}  // namespace atomplan::planner
