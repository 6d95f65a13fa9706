#include "atomspace/types.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include <absl/container/flat_hash_map.h>
#include <absl/strings/string_view.h>

namespace atomplan::atomspace {
namespace {

struct Row {
  const char* name;
  const char* parents;  // space-separated long names; "" for Atom
};

// OpenCog's hierarchy (atom_types.script of the 2023 AtomSpace), restricted to
// the types a planner and the OpenCog example files use. The first
// types::kNamedTypeCount rows are in the order of the enum in types.h.
constexpr Row kTable[] = {
    {"Atom", ""},
    {"Node", "Atom"},
    {"Link", "Atom"},
    {"OrderedLink", "Link"},
    {"UnorderedLink", "Link"},
    {"ConceptNode", "Node"},
    {"PredicateNode", "Node"},
    {"GroundedPredicateNode", "PredicateNode"},
    {"DefinedPredicateNode", "PredicateNode"},
    {"SchemaNode", "Node"},
    {"GroundedSchemaNode", "SchemaNode"},
    {"DefinedSchemaNode", "SchemaNode"},
    {"VariableNode", "Node"},
    {"GlobNode", "Node"},
    {"TypeNode", "Node"},
    {"NumberNode", "Node"},
    {"AnchorNode", "Node"},
    {"ListLink", "OrderedLink"},
    {"SetLink", "UnorderedLink"},
    {"MemberLink", "OrderedLink"},
    {"InheritanceLink", "OrderedLink"},
    {"EvaluationLink", "OrderedLink"},
    {"ExecutionLink", "OrderedLink"},
    {"ContextLink", "OrderedLink"},
    {"StateLink", "OrderedLink"},
    {"DefineLink", "OrderedLink"},
    {"AndLink", "UnorderedLink"},
    {"OrLink", "UnorderedLink"},
    {"NotLink", "UnorderedLink"},
    {"PresentLink", "UnorderedLink"},
    {"AbsentLink", "UnorderedLink"},
    {"AlwaysLink", "OrderedLink"},
    {"ChoiceLink", "UnorderedLink"},
    {"EqualLink", "UnorderedLink"},
    {"IdenticalLink", "UnorderedLink"},
    {"GreaterThanLink", "OrderedLink"},
    {"VariableList", "OrderedLink"},
    {"VariableSet", "UnorderedLink"},
    {"TypedVariableLink", "OrderedLink"},
    {"TypeChoice", "UnorderedLink"},
    {"SignatureLink", "OrderedLink"},
    {"QueryLink", "OrderedLink"},
    {"BindLink", "QueryLink"},
    {"GetLink", "OrderedLink"},
    {"MeetLink", "OrderedLink"},
    {"SatisfactionLink", "OrderedLink"},
    {"PutLink", "OrderedLink"},
    {"LambdaLink", "OrderedLink"},
    {"DeleteLink", "OrderedLink"},
    {"QuoteLink", "OrderedLink"},
    {"UnquoteLink", "OrderedLink"},
    {"ImplicationLink", "OrderedLink"},
    {"TrueLink", "OrderedLink"},
    {"FalseLink", "OrderedLink"},
    {"SequentialAndLink", "OrderedLink"},
    {"SequentialOrLink", "OrderedLink"},
    {"SubsetLink", "OrderedLink"},
    // Types that only appear in Atomese files.
    {"WordNode", "Node"},
    {"WordInstanceNode", "Node"},
    {"SentenceNode", "Node"},
    {"DefinedLinguisticRelationshipNode", "Node"},
    {"PrepositionalRelationshipNode", "Node"},
    {"DefinedTypeNode", "TypeNode"},
    {"TypeInhNode", "TypeNode"},
    {"TypeCoInhNode", "TypeNode"},
    {"SimilarityLink", "UnorderedLink"},
    {"AssociativeLink", "OrderedLink"},
    {"ExecutionOutputLink", "OrderedLink"},
    {"LocalQuoteLink", "OrderedLink"},
    {"DualLink", "OrderedLink"},
    {"RuleLink", "OrderedLink"},
    {"IntervalLink", "OrderedLink"},
    {"TypeSetLink", "UnorderedLink"},
    {"TypeIntersectionLink", "UnorderedLink"},
    {"ArrowLink", "OrderedLink"},
    {"TypedAtomLink", "OrderedLink"},
    {"PlusLink", "OrderedLink"},
    {"MinusLink", "OrderedLink"},
    {"TimesLink", "OrderedLink"},
    {"DivideLink", "OrderedLink"},
    {"EquivalenceLink", "UnorderedLink"},
    {"ForAllLink", "OrderedLink"},
    {"ExistsLink", "OrderedLink"},
    {"UniqueLink", "OrderedLink"},
    // Storage (persist/verbs.h): OpenCog's StorageNode, its PostgreSQL node,
    // and atomplan's SQLite node (OpenCog's RocksStorageNode's place).
    {"StorageNode", "Node"},
    {"PostgresStorageNode", "StorageNode"},
    {"SQLiteStorageNode", "StorageNode"},
};

std::string short_of(std::string_view name) {
  for (std::string_view suffix : {"Node", "Link"}) {
    if (name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix) {
      return std::string(name.substr(0, name.size() - suffix.size()));
    }
  }
  return std::string(name);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                  std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

const absl::flat_hash_map<std::string, Type>& name_index(const std::vector<TypeInfo>& info) {
  static const absl::flat_hash_map<std::string, Type> index = [&] {
    absl::flat_hash_map<std::string, Type> m;
    for (std::size_t i = 0; i < info.size(); ++i) {
      m.emplace(info[i].name, static_cast<Type>(i));
      m.emplace(info[i].short_name, static_cast<Type>(i));
    }
    return m;
  }();
  return index;
}

}  // namespace

TypeRegistry::TypeRegistry() {
  std::unordered_map<std::string, Type> by_name;
  for (const Row& row : kTable) {
    TypeInfo ti;
    ti.name = row.name;
    ti.short_name = short_of(row.name);
    std::string_view parents = row.parents;
    while (!parents.empty()) {
      auto space = parents.find(' ');
      std::string p(parents.substr(0, space));
      auto it = by_name.find(p);
      if (it == by_name.end()) throw std::logic_error("type table: unknown parent " + p);
      ti.parents.push_back(it->second);
      parents = space == std::string_view::npos ? std::string_view{} : parents.substr(space + 1);
    }
    by_name.emplace(ti.name, static_cast<Type>(info_.size()));
    info_.push_back(std::move(ti));
  }
  const std::size_t words = (info_.size() + 63) / 64;
  ancestors_.assign(info_.size(), std::vector<std::uint64_t>(words, 0));
  for (std::size_t t = 0; t < info_.size(); ++t) {
    ancestors_[t][t / 64] |= std::uint64_t{1} << (t % 64);
    for (Type p : info_[t].parents) {  // parents precede children in the table
      for (std::size_t w = 0; w < words; ++w) ancestors_[t][w] |= ancestors_[p][w];
    }
  }
  for (std::size_t t = 0; t < info_.size(); ++t) {
    auto ty = static_cast<Type>(t);
    info_[t].is_node = is_a(ty, types::kNode);
    info_[t].is_unordered = is_a(ty, types::kUnorderedLink);
  }
  if (info_[types::kFalseLink].name != "FalseLink" || info_[types::kConceptNode].name != "ConceptNode") {
    throw std::logic_error("type table out of step with types.h");
  }
}

const TypeRegistry& TypeRegistry::instance() {
  static const TypeRegistry registry;
  return registry;
}

std::optional<Type> TypeRegistry::find(std::string_view name) const {
  const auto& index = name_index(info_);
  auto it = index.find(absl::string_view(name.data(), name.size()));
  if (it == index.end()) return std::nullopt;
  return it->second;
}

std::string TypeRegistry::nearest(std::string_view name) const {
  std::string best;
  std::size_t best_d = ~std::size_t{0};
  for (const TypeInfo& ti : info_) {
    for (const std::string* candidate : {&ti.name, &ti.short_name}) {
      std::size_t d = edit_distance(name, *candidate);
      if (d < best_d) {
        best_d = d;
        best = ti.name;
      }
    }
  }
  return best;
}

}  // namespace atomplan::atomspace
