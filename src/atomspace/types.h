// Atom types: one table with OpenCog's names, short names and hierarchy.
//
// A Type is a small integer index into the registry. The registry is built once
// from the table in types.cc and never changes at run time, so a Type is cheap
// to copy and compare, and is_a() is a bit test.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace atomplan::atomspace {

using Type = std::uint16_t;

// The types the C++ code refers to by name. The full list (with the types that
// only appear in Atomese files) is the table in types.cc; these constants must
// match its order, which a static check in types.cc enforces.
namespace types {
enum : Type {
  kAtom,
  kNode,
  kLink,
  kOrderedLink,
  kUnorderedLink,
  kConceptNode,
  kPredicateNode,
  kGroundedPredicateNode,
  kDefinedPredicateNode,
  kSchemaNode,
  kGroundedSchemaNode,
  kDefinedSchemaNode,
  kVariableNode,
  kGlobNode,
  kTypeNode,
  kNumberNode,
  kAnchorNode,
  kListLink,
  kSetLink,
  kMemberLink,
  kInheritanceLink,
  kEvaluationLink,
  kExecutionLink,
  kContextLink,
  kStateLink,
  kDefineLink,
  kAndLink,
  kOrLink,
  kNotLink,
  kPresentLink,
  kAbsentLink,
  kAlwaysLink,
  kChoiceLink,
  kEqualLink,
  kIdenticalLink,
  kGreaterThanLink,
  kVariableList,
  kVariableSet,
  kTypedVariableLink,
  kTypeChoice,
  kSignatureLink,
  kQueryLink,
  kBindLink,
  kGetLink,
  kMeetLink,
  kSatisfactionLink,
  kPutLink,
  kLambdaLink,
  kDeleteLink,
  kQuoteLink,
  kUnquoteLink,
  kImplicationLink,
  kTrueLink,
  kFalseLink,
  kSequentialAndLink,
  kSequentialOrLink,
  kSubsetLink,
  kNamedTypeCount  // not a type: the number of named constants above
};
}  // namespace types

struct TypeInfo {
  std::string name;        // "ConceptNode"
  std::string short_name;  // "Concept"
  std::vector<Type> parents;
  bool is_node = false;
  bool is_unordered = false;
};

class TypeRegistry {
 public:
  static const TypeRegistry& instance();

  std::size_t size() const { return info_.size(); }
  const TypeInfo& info(Type t) const { return info_[t]; }
  const std::string& name(Type t) const { return info_[t].name; }
  bool is_node(Type t) const { return info_[t].is_node; }
  bool is_link(Type t) const { return !info_[t].is_node && t != types::kAtom; }
  bool is_unordered(Type t) const { return info_[t].is_unordered; }
  // True when `t` is `ancestor` or inherits from it (directly or not).
  bool is_a(Type t, Type ancestor) const {
    return (ancestors_[t][ancestor / 64] >> (ancestor % 64)) & 1U;
  }

  // Accepts the long name ("ConceptNode") and the short one ("Concept").
  std::optional<Type> find(std::string_view name) const;
  // The known type name closest to `name` (for "did you mean" messages).
  std::string nearest(std::string_view name) const;

 private:
  TypeRegistry();
  std::vector<TypeInfo> info_;
  std::vector<std::vector<std::uint64_t>> ancestors_;
};

inline const std::string& type_name(Type t) { return TypeRegistry::instance().name(t); }

}  // namespace atomplan::atomspace
