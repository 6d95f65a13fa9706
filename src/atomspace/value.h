// Value: what executing an atom can give back, as in OpenCog: an atom, a
// LinkValue (a list of atoms that is not itself an atom), a QueueValue (what
// OpenCog's QueryLink and MeetLink give: one member per result, each an atom
// or, for a MeetLink of several variables, a LinkValue of the grounding), a
// truth value, or nothing (printed #f, as Guile shows a null handle).
//
// Values kept on atoms under a key (cog-set-value!, atomspace.h) are atoms'
// LinkValues, FloatValues, StringValues and truth values.
#pragma once

#include <string>
#include <vector>

#include "atomplan/handle.h"
#include "atomspace/truth_value.h"

namespace atomplan::atomspace {

struct Value {
  enum class Kind { kNone, kAtom, kLinkValue, kQueueValue, kTruthValue, kFloatValue, kStringValue };
  Kind kind = Kind::kNone;
  Handle atom;
  std::vector<Handle> items;  // kLinkValue: its atoms; kQueueValue: members that are atoms
  // kQueueValue: members that are LinkValues (used instead of items when any is).
  std::vector<std::vector<Handle>> rows;
  TruthValue tv;
  std::vector<double> floats;        // kFloatValue
  std::vector<std::string> strings;  // kStringValue

  static Value none() { return {}; }
  static Value of(Handle h) { return h ? Value{Kind::kAtom, h, {}, {}, {}} : Value{}; }
  static Value link_value(std::vector<Handle> items) { return {Kind::kLinkValue, {}, std::move(items), {}, {}}; }
  static Value queue(std::vector<Handle> items) { return {Kind::kQueueValue, {}, std::move(items), {}, {}}; }
  static Value queue_of_rows(std::vector<std::vector<Handle>> rows) {
    return {Kind::kQueueValue, {}, {}, std::move(rows), {}};
  }
  static Value truth(TruthValue tv) { return {Kind::kTruthValue, {}, {}, {}, tv}; }
  static Value float_value(std::vector<double> f) { return {Kind::kFloatValue, {}, {}, {}, {}, std::move(f), {}}; }
  static Value string_value(std::vector<std::string> s) {
    return {Kind::kStringValue, {}, {}, {}, {}, {}, std::move(s)};
  }
  // May be kept on an atom (not an atom, nothing or a QueueValue).
  bool storable() const {
    return kind == Kind::kLinkValue || kind == Kind::kTruthValue || kind == Kind::kFloatValue ||
           kind == Kind::kStringValue;
  }
  friend bool operator==(const Value&, const Value&) = default;
  bool is_atom() const { return kind == Kind::kAtom; }
};

}  // namespace atomplan::atomspace
