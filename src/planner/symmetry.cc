#include "planner/symmetry.h"

#include <algorithm>
#include <map>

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
    cl.slot.assign(members.size() * cl.templates, -1);
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (auto [j, f] : per_member[i]) cl.slot[i * cl.templates + j] = static_cast<std::int32_t>(f);
    }
    sym.classes_.push_back(std::move(cl));
  }
  sym.outside_.assign(sym.words_, ~std::uint64_t{0});
  std::size_t sig_bits = 0;
  for (const Class& c : sym.classes_) {
    for (std::int32_t f : c.slot) {
      if (f >= 0) sym.outside_[f >> 6] &= ~(std::uint64_t{1} << (f & 63));
    }
    sig_bits += c.members.size() * c.templates;
  }
  sym.key_words_ = sym.words_ + (sig_bits + 63) / 64;
  return sym;
}

std::vector<std::vector<Handle>> ObjectSymmetries::classes() const {
  std::vector<std::vector<Handle>> r;
  for (const Class& c : classes_) r.push_back(c.members);
  return r;
}

void ObjectSymmetries::canonicalize(const std::uint64_t* bits, std::uint64_t* out) const {
  for (std::size_t w = 0; w < words_; ++w) out[w] = bits[w] & outside_[w];
  std::fill(out + words_, out + key_words_, 0);
  std::size_t at = 0;  // the next bit of the signature part
  auto append = [&](std::uint64_t value, std::size_t width) {
    std::uint64_t* word = out + words_ + at / 64;
    const std::size_t shift = at % 64;
    word[0] |= value << shift;
    if (shift + width > 64) word[1] |= value >> (64 - shift);
    at += width;
  };
  std::vector<std::uint64_t>& sig = sig_;
  for (const Class& c : classes_) {
    const std::size_t k = c.members.size();
    const std::size_t t = c.templates;
    sig.resize(k);
    // Each member's signature, kept sorted (insertion; classes are small).
    for (std::size_t i = 0; i < k; ++i) {
      const std::int32_t* slot = c.slot.data() + i * t;
      std::uint64_t s = 0;
      for (std::size_t j = 0; j < t; ++j) {
        const std::int32_t f = slot[j];
        if (f >= 0) s |= ((bits[f >> 6] >> (f & 63)) & 1U) << j;
      }
      std::size_t p = i;
      for (; p > 0 && sig[p - 1] < s; --p) sig[p] = sig[p - 1];
      sig[p] = s;
    }
    for (std::size_t i = 0; i < k; ++i) append(sig[i], t);
  }
}

}  // namespace atomplan::planner
