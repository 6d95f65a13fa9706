// How Store::read_atoms reads (internal to the store): atoms are staged from
// their rows and checked as a whole (types, member lists, truth values, that
// every member is stored and no link holds itself, the values' shapes), and
// only then added to a space, members first, with their truth values and
// values. Nothing is added when anything is wrong.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <absl/container/flat_hash_map.h>
#include <nlohmann/json.hpp>

#include "atomplan/result.h"
#include "atomspace/atomspace.h"
#include "persist/sql.h"

namespace atomplan::persist {

// The statements a read needs (the store's own, prepared once).
struct ReadStatements {
  Statement& get;         // one atom's type, body, strength, confidence
  Statement& all;         // every atom's, then its id
  Statement& values_of;   // one atom's values: key, value
  Statement& all_values;  // every value: atom, key, value
};

class StagedAtoms {
 public:
  StagedAtoms(ReadStatements st, const std::string& url) : st_(st), url_(url) {}

  // Stages every stored atom and value, or the atoms `wanted` with what they
  // hold, their values and the atoms those name.
  Status stage_all();
  Status stage_wanted(const std::vector<std::int64_t>& wanted);
  // Checks the staged atoms and values as a whole; the error says what is wrong.
  Status check();
  // Adds the atoms `order` (with their members, truth values and values) to
  // `space`; undone if the space refuses one. `only` with stage_all: of that
  // type alone. `wanted`: the atoms whose values are replaced by the stored ones.
  Result<std::vector<atomspace::Handle>> add(atomspace::AtomSpace& space, const std::vector<std::int64_t>& order,
                                             bool replace_values);
  // The ids to add in a whole read: every staged atom (of type `only`), by id.
  std::vector<std::int64_t> ids(std::optional<atomspace::Type> only) const;
  // The stored id of each atom added, by the atom.
  const absl::flat_hash_map<std::int64_t, atomspace::Handle>& made() const { return made_; }

 private:
  struct Atom {
    atomspace::Type type;
    bool node;
    std::string name;
    std::vector<std::int64_t> members;
    std::optional<atomspace::TruthValue> tv;
  };
  struct RawValue {
    std::int64_t atom, key;
    nlohmann::json json;
  };
  void stage(std::int64_t id, std::string_view type, std::string_view body, const Row& r);
  Status stage_ids(std::vector<std::int64_t> queue);
  void keep_value(std::int64_t atom, std::int64_t key, std::string_view text);
  Status check_members() const;
  Status check_values();
  atomspace::Handle make(atomspace::AtomSpace& space, std::int64_t id);
  void set_values(atomspace::AtomSpace& space, const std::vector<std::int64_t>& wanted, bool replace_values);
  Status bad(const std::string& why) const;

  ReadStatements st_;
  const std::string& url_;
  absl::flat_hash_map<std::int64_t, Atom> staged_;
  std::vector<RawValue> raw_;
  std::vector<std::pair<std::int64_t, RawValue>> values_;  // checked
  std::string why_;  // the first thing found wrong
  absl::flat_hash_map<std::int64_t, atomspace::Handle> made_;
  std::vector<atomspace::Handle> added_;  // atoms new to the space, to undo
};

}  // namespace atomplan::persist
