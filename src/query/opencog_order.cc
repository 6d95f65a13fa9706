#include "query/opencog_order.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "atomspace/types.h"
#include "query/opencog_hash.h"

namespace atomplan::query {
namespace {

namespace types = atomspace::types;
using atomspace::Type;

struct OcType {
  int rank;  // place in OpenCog's atom_types.script: types compare by it
  bool unordered;
};

// The types queries hold, in the order OpenCog 2023 numbers them, with
// OpenCog's ordered/unordered (ChoiceLink is ordered, AlwaysLink unordered);
// indexed by atomplan's Type. A type no generated query holds comes after the
// listed ones, in atomplan's order.
const std::vector<OcType>& oc_types() {
  static const std::vector<OcType> table = [] {
    static constexpr std::string_view kOrder[] = {
        "ConceptNode",    "NumberNode",     "OrderedLink",     "UnorderedLink",      "PredicateNode",
        "ListLink",       "SetLink",        "MemberLink",      "SubsetLink",         "ContextLink",
        "TrueLink",       "FalseLink",      "AndLink",         "OrLink",             "NotLink",
        "SequentialAndLink", "SequentialOrLink", "ChoiceLink", "PresentLink",        "AbsentLink",
        "AlwaysLink",     "VariableNode",   "VariableList",    "VariableSet",        "GlobNode",
        "QuoteLink",      "UnquoteLink",    "LocalQuoteLink",  "DeleteLink",         "UniqueLink",
        "StateLink",      "DefineLink",     "LambdaLink",      "PutLink",            "MeetLink",
        "GetLink",        "QueryLink",      "BindLink",        "DualLink",           "EvaluationLink",
        "TypeNode",       "TypeChoice",     "SignatureLink",   "TypedVariableLink",  "AnchorNode",
        "GreaterThanLink", "IdenticalLink", "EqualLink",       "SatisfactionLink",   "ExecutionOutputLink",
        "SchemaNode",     "GroundedPredicateNode", "DefinedPredicateNode", "GroundedSchemaNode",
        "DefinedSchemaNode", "ImplicationLink", "InheritanceLink", "AssociativeLink", "EquivalenceLink",
        "ExecutionLink",
    };
    // OpenCog's unordered links among them (its ChoiceLink is ordered, its AlwaysLink unordered).
    static constexpr std::string_view kUnordered[] = {"UnorderedLink", "SetLink", "AndLink", "OrLink", "NotLink",
                                                      "PresentLink", "AbsentLink", "AlwaysLink", "VariableSet",
                                                      "IdenticalLink", "EqualLink", "EquivalenceLink"};
    const auto& reg = atomspace::TypeRegistry::instance();
    std::vector<OcType> t(reg.size());
    for (std::size_t type = 0; type < reg.size(); ++type) {
      t[type] = OcType{1000 + static_cast<int>(type), reg.is_unordered(static_cast<Type>(type))};
    }
    for (std::size_t i = 0; i < std::size(kOrder); ++i) {
      auto type = reg.find(kOrder[i]);
      if (!type) continue;
      const bool unordered = std::find(std::begin(kUnordered), std::end(kUnordered), kOrder[i]) != std::end(kUnordered);
      t[*type] = OcType{static_cast<int>(i), unordered};
    }
    return t;
  }();
  return table;
}

OcType oc_type(const AtomView& v, Handle h) { return oc_types()[v.type(h)]; }

using Path = std::vector<std::pair<int, int>>;  // (type number, index) from the variable up
using Paths = std::multiset<Path>;

class Scraper {
 public:
  Scraper(const AtomView& v, std::span<const Handle> vars) : v_(v), content_(v), wanted_(vars.begin(), vars.end()) {}

  void collect_paths(std::span<const Handle> terms) {
    const OcType ordered = oc_types()[types::kOrderedLink];
    for (std::size_t i = 0; i < terms.size(); ++i) {
      Path p{{ordered.rank, static_cast<int>(i)}};
      paths_below(terms[i], p);
    }
  }

  void order(Handle h, std::vector<Handle>& out) const {
    if (is_variable(h)) {
      if (wanted_.count(h) && std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
      return;
    }
    if (v_.is_node(h)) return;
    if (v_.type(h) == types::kQuoteLink) return;  // quoted variables are not free
    for (Handle o : members(h)) order(o, out);
  }

 private:
  bool is_variable(Handle h) const {
    Type t = v_.type(h);
    return t == types::kVariableNode || t == types::kGlobNode;
  }

  // Paths are built from the variable up: the innermost link first.
  void paths_below(Handle h, const Path& above) {
    if (is_variable(h)) {
      paths_[h].insert(above);
      return;
    }
    if (v_.is_node(h)) return;
    OcType t = oc_type(v_, h);
    auto out = v_.outgoing(h);
    for (std::size_t i = 0; i < out.size(); ++i) {
      Path p;
      p.reserve(above.size() + 1);
      p.emplace_back(t.rank, t.unordered ? 0 : static_cast<int>(i));
      p.insert(p.end(), above.begin(), above.end());
      paths_below(out[i], p);
    }
  }

  std::vector<Handle> members(Handle h) const {
    auto out = v_.outgoing(h);
    std::vector<Handle> m(out.begin(), out.end());
    if (oc_type(v_, h).unordered) sort(m);
    return m;
  }

  void sort(std::vector<Handle>& m) const {
    std::sort(m.begin(), m.end(), [&](Handle a, Handle b) { return less(a, b); });
  }

  const Paths& paths(Handle var) const {
    static const Paths kNone;
    auto it = paths_.find(var);
    return it == paths_.end() ? kNone : it->second;
  }

  bool less(Handle a, Handle b) const {
    int ta = oc_type(v_, a).rank, tb = oc_type(v_, b).rank;
    if (ta != tb) return ta < tb;
    if (!v_.is_node(a)) {
      auto oa = v_.outgoing(a), ob = v_.outgoing(b);
      if (oa.size() != ob.size()) return oa.size() < ob.size();
      std::vector<Handle> ma = members(a), mb = members(b);
      for (std::size_t i = 0; i < ma.size(); ++i) {
        if (!equivalent(ma[i], mb[i])) return less(ma[i], mb[i]);
      }
      return false;
    }
    // Constant nodes: OpenCog compares them by content (Handle's operator<:
    // the atoms' content hashes first).
    if (!is_variable(a)) return content_.less(a, b);
    return paths(a) < paths(b);
  }

  bool equivalent(Handle a, Handle b) const {
    if (oc_type(v_, a).rank != oc_type(v_, b).rank) return false;
    if (is_variable(a)) return paths(a) == paths(b);
    if (v_.is_node(a)) return a == b;
    auto oa = v_.outgoing(a), ob = v_.outgoing(b);
    if (oa.size() != ob.size()) return false;
    std::vector<Handle> ma = members(a), mb = members(b);
    for (std::size_t i = 0; i < ma.size(); ++i) {
      if (!equivalent(ma[i], mb[i])) return false;
    }
    return true;
  }

  const AtomView& v_;
  mutable OpenCogOrder content_;
  std::set<Handle> wanted_;
  std::map<Handle, Paths> paths_;
};

}  // namespace

std::vector<Handle> opencog_variable_order(const AtomView& view, std::span<const Handle> terms,
                                           std::span<const Handle> vars) {
  Scraper s(view, vars);
  s.collect_paths(terms);
  std::vector<Handle> out;
  for (Handle t : terms) s.order(t, out);
  for (Handle v : vars) {
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

}  // namespace atomplan::query
