#include "planner/analysis/symmetry.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include <absl/container/flat_hash_map.h>
#include <absl/container/flat_hash_set.h>

#include "atomese/writer.h"

namespace atomplan::planner {
namespace {

using NodeSet = absl::flat_hash_set<Handle>;
using Signatures = absl::flat_hash_map<Handle, std::vector<std::string>>;

// The nodes inside an atom.
void nodes_of(const AtomSpace& kb, Handle h, NodeSet& out) {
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

// The nodes that are no candidates: those the actions name, and the goal's
// unless it is a set of facts (that must hold, or must not: then the goal's
// facts about a candidate join its signature, so that a class's members are
// wanted alike, gripper's balls all wanted in room b); and kinds (the targets
// of InheritanceLinks: "object", a PDDL type), which relate every member of
// a class.
NodeSet named_nodes(const Task& task, bool goal_facts) {
  const AtomSpace& kb = *task.kb;
  NodeSet named;
  if (!goal_facts) nodes_of(kb, task.goal_atom, named);
  for (const Action& a : task.actions) nodes_of(kb, a.query, named);
  for (Handle f : task.static_facts) {
    if (kb.type(f) == atomspace::types::kInheritanceLink && kb.outgoing(f).size() == 2) named.insert(kb.outgoing(f)[1]);
  }
  return named;
}

// The candidates (the other nodes of the facts), and for each the others a
// fact holds it with.
void candidates_of(const AtomSpace& kb, const std::vector<Handle>& facts, const NodeSet& named, NodeSet& candidates,
                   absl::flat_hash_map<Handle, NodeSet>& partners) {
  for (Handle f : facts) {
    NodeSet ns;
    nodes_of(kb, f, ns);
    std::vector<Handle> here;
    for (Handle n : ns) {
      if (!named.contains(n)) here.push_back(n);
    }
    for (Handle n : here) candidates.insert(n);
    for (Handle a : here) {
      for (Handle b : here) {
        if (a != b) partners[a].insert(b);
      }
    }
  }
}

// A fact about two candidates entangles them (a class's signatures are facts
// about one member). Rather than give up both, as few as can be are taken as
// fixed objects: a greedy vertex cover of the entanglement graph, the
// candidate in most pairs first (childsnack's trays are fixed, and its
// sandwiches, each on one of the trays, become a class). Degrees fall as
// partners are fixed; a candidate whose partners are all fixed by its turn
// stays free.
NodeSet entangled_of(const absl::flat_hash_map<Handle, NodeSet>& partners) {
  std::vector<std::pair<std::size_t, Handle>> by_degree;
  for (const auto& [n, ps] : partners) by_degree.emplace_back(ps.size(), n);
  std::sort(by_degree.begin(), by_degree.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  NodeSet entangled;
  for (const auto& [degree, n] : by_degree) {
    const auto& ps = partners.at(n);
    if (std::any_of(ps.begin(), ps.end(), [&](Handle p) { return !entangled.contains(p); })) entangled.insert(n);
  }
  return entangled;
}

// The static signature of each free candidate: the templates of the static
// facts (and, with `goal_facts`, of the goal's facts) that hold it, one pass
// over the facts. Nullopt when `stop` ends it.
std::optional<Signatures> static_signatures(const Task& task, const GroundedTask& g, const NodeSet& candidates,
                                            const NodeSet& entangled, bool goal_facts, const StopFlag* stop) {
  const AtomSpace& kb = *task.kb;
  Signatures sig;
  auto free = [&](Handle n) { return candidates.contains(n) && !entangled.contains(n); };
  NodeSet ns;
  for (std::size_t i = 0; i < task.static_facts.size(); ++i) {
    if ((i & 1023) == 0 && stop_requested(stop)) return std::nullopt;
    Handle f = task.static_facts[i];
    ns.clear();
    nodes_of(kb, f, ns);
    for (Handle n : ns) {
      if (free(n)) sig[n].push_back(template_of(kb, f, n));
    }
  }
  if (!goal_facts) return sig;
  for (const auto* list : {&g.goal_facts(), &g.goal_negative_facts()}) {
    const std::string kind = list == &g.goal_facts() ? "goal " : "goal not ";
    for (std::uint32_t f : *list) {
      ns.clear();
      nodes_of(kb, g.fact(f), ns);
      for (Handle n : ns) {
        if (free(n)) sig[n].push_back(kind + template_of(kb, g.fact(f), n));
      }
    }
  }
  return sig;
}

}  // namespace

std::optional<ObjectSymmetries::Class> ObjectSymmetries::make_class(const AtomSpace& kb, const GroundedTask& g,
                                                                    const std::vector<Handle>& members,
                                                                    const StopFlag* stop, bool& stopped) {
  Class cl;
  cl.members = members;
  std::map<std::string, std::size_t> templ;
  std::vector<std::vector<std::pair<std::size_t, std::uint32_t>>> per_member(members.size());
  absl::flat_hash_map<Handle, std::size_t> member_index;
  for (std::size_t i = 0; i < members.size(); ++i) member_index[members[i]] = i;
  NodeSet ns;
  std::vector<std::size_t> here;
  for (std::uint32_t f = 0; f < g.num_facts(); ++f) {
    if ((f & 1023) == 0 && stop_requested(stop)) {
      stopped = true;
      return std::nullopt;
    }
    ns.clear();
    nodes_of(kb, g.fact(f), ns);
    here.clear();
    for (Handle n : ns) {
      if (auto it = member_index.find(n); it != member_index.end()) here.push_back(it->second);
    }
    std::sort(here.begin(), here.end());  // in member order
    for (std::size_t i : here) {
      auto [it, fresh] = templ.try_emplace(template_of(kb, g.fact(f), members[i]), templ.size());
      per_member[i].emplace_back(it->second, f);
    }
  }
  cl.templates = templ.size();
  // Nothing to reorder if no state fact is about the class; signatures are
  // 64-bit masks, so wider classes are left alone.
  if (cl.templates == 0 || cl.templates > 64) return std::nullopt;
  cl.slot.assign(members.size() * cl.templates, -1);
  for (std::size_t i = 0; i < members.size(); ++i) {
    for (auto [j, f] : per_member[i]) cl.slot[i * cl.templates + j] = static_cast<std::int32_t>(f);
  }
  return cl;
}

void ObjectSymmetries::finish(const GroundedTask& g, bool byte_tables) {
  outside_.assign(words_, ~std::uint64_t{0});
  std::size_t sig_bits = 0;
  for (const Class& c : classes_) {
    for (std::int32_t f : c.slot) {
      if (f >= 0) outside_[f >> 6] &= ~(std::uint64_t{1} << (f & 63));
    }
    sig_bits += c.members.size() * c.templates;
  }
  sig_words_ = (sig_bits + 63) / 64;
  key_words_ = words_ + sig_words_;
  if (byte_tables) build_byte_tables();
  if (classes_.empty()) return;
  keeps_.reserve(g.operators().size());
  auto in_class = [&](std::uint32_t f) { return ((outside_[f >> 6] >> (f & 63)) & 1U) == 0; };
  for (const Operator& o : g.operators()) {
    const bool moves = std::any_of(o.add.begin(), o.add.end(), in_class) || std::any_of(o.del.begin(), o.del.end(), in_class);
    keeps_.push_back(moves ? 0 : 1);
  }
  build_steps(g);
}

ObjectSymmetries ObjectSymmetries::find(const Task& task, const GroundedTask& g, bool byte_tables,
                                        const StopFlag* stop) {
  ObjectSymmetries sym;
  sym.words_ = g.words();
  if (g.has_conditional_effects()) return sym;  // the checks below read unconditional effects alone
  const AtomSpace& kb = *task.kb;
  const bool goal_facts = g.goal_is_ground() && g.goal_reachable();
  const NodeSet named = named_nodes(task, goal_facts);
  std::vector<Handle> facts = task.static_facts;
  for (std::uint32_t f = 0; f < g.num_facts(); ++f) facts.push_back(g.fact(f));
  NodeSet candidates;
  absl::flat_hash_map<Handle, NodeSet> partners;
  candidates_of(kb, facts, named, candidates, partners);
  if (stop_requested(stop)) return ObjectSymmetries{};
  const NodeSet entangled = entangled_of(partners);
  if (stop_requested(stop)) return ObjectSymmetries{};
  std::optional<Signatures> static_sig = static_signatures(task, g, candidates, entangled, goal_facts, stop);
  if (!static_sig) return ObjectSymmetries{};
  // The classes: the free candidates of one type grouped by signature.
  std::map<std::vector<std::string>, std::vector<Handle>> by_signature;
  std::vector<Handle> sorted(candidates.begin(), candidates.end());
  std::sort(sorted.begin(), sorted.end());
  for (Handle c : sorted) {
    if (entangled.contains(c)) continue;
    std::vector<std::string> sig = std::move((*static_sig)[c]);
    std::sort(sig.begin(), sig.end());
    sig.push_back("type " + std::to_string(kb.type(c)));
    by_signature[sig].push_back(c);
  }
  for (auto& [sig, members] : by_signature) {
    if (members.size() < 2) continue;
    bool stopped = false;
    std::optional<Class> cl = make_class(kb, g, members, stop, stopped);
    if (stopped) return ObjectSymmetries{};
    if (cl) sym.classes_.push_back(std::move(*cl));
  }
  sym.finish(g, byte_tables);
  return sym;
}

}  // namespace atomplan::planner
