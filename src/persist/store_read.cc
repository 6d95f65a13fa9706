#include "persist/store_read.h"

#include <algorithm>
#include <charconv>

#include "atomspace/types.h"

namespace atomplan::persist {

using atomspace::AtomSpace;
using atomspace::Handle;
using atomspace::TruthValue;
using atomspace::TypeRegistry;
using atomspace::Value;

Status StagedAtoms::bad(const std::string& why) const {
  return Error{"the knowledge base " + url_ + " has bad content: " + why + "; nothing was read"};
}

void StagedAtoms::stage(std::int64_t id, std::string_view type, std::string_view body, const Row& r) {
  const auto& reg = TypeRegistry::instance();
  auto t = reg.find(type);
  if (!t || *t == atomspace::types::kAtom || *t == atomspace::types::kLink || *t == atomspace::types::kNode) {
    if (why_.empty()) why_ = "atom " + std::to_string(id) + " has the unknown type '" + std::string(type) + "'";
    return;
  }
  Atom s{*t, reg.is_node(*t), {}, {}, {}};
  if (s.node) {
    s.name = body;
  } else {
    const char* p = body.data();
    const char* end = body.data() + body.size();
    while (p < end) {
      std::int64_t m = 0;
      auto res = std::from_chars(p, end, m);
      if (res.ec != std::errc() || m <= 0) {
        if (why_.empty()) why_ = "atom " + std::to_string(id) + " (" + std::string(type) + ") has a bad member list";
        return;
      }
      s.members.push_back(m);
      p = res.ptr;
      if (p < end && *p == ' ') ++p;
    }
  }
  if (!r.null(2) && !r.null(3)) {
    TruthValue tv{r.real(2), r.real(3)};
    if (!(tv.strength >= 0 && tv.strength <= 1 && tv.confidence >= 0 && tv.confidence <= 1)) {
      if (why_.empty()) why_ = "atom " + std::to_string(id) + " has a truth value out of [0, 1]";
      return;
    }
    s.tv = tv;
  }
  staged_.emplace(id, std::move(s));
}

// Atoms by id, with what they hold.
Status StagedAtoms::stage_ids(std::vector<std::int64_t> queue) {
  while (!queue.empty() && why_.empty()) {
    std::int64_t id = queue.back();
    queue.pop_back();
    if (staged_.contains(id)) continue;
    bool found = false;
    if (Status s = st_.get.run({id}, [&](const Row& r) {
          found = true;
          stage(id, r.text(0), r.text(1), r);
        });
        !s) {
      return s;
    }
    if (!found) {
      why_ = "a link or value refers to atom " + std::to_string(id) + ", which is not stored";
      break;
    }
    if (auto it = staged_.find(id); it != staged_.end()) {
      for (std::int64_t m : it->second.members) queue.push_back(m);
    }
  }
  return Ok{};
}

void StagedAtoms::keep_value(std::int64_t atom, std::int64_t key, std::string_view text) {
  raw_.push_back({atom, key, nlohmann::json::parse(text, nullptr, false)});
}

Status StagedAtoms::stage_all() {
  if (Status s = st_.all.run({}, [&](const Row& r) { stage(r.integer(4), r.text(0), r.text(1), r); }); !s) return s;
  return st_.all_values.run({}, [&](const Row& r) { keep_value(r.integer(0), r.integer(1), r.text(2)); });
}

Status StagedAtoms::stage_wanted(const std::vector<std::int64_t>& wanted) {
  if (Status s = stage_ids(wanted); !s) return s;
  // Their values, and the atoms those name (keys, the members of a LinkValue).
  for (std::int64_t id : wanted) {
    if (Status s = st_.values_of.run({id}, [&](const Row& r) { keep_value(id, r.integer(0), r.text(1)); }); !s) {
      return s;
    }
  }
  std::vector<std::int64_t> named;
  for (const RawValue& v : raw_) {
    named.push_back(v.key);
    if (v.json.is_object() && v.json.contains("link") && v.json["link"].is_array()) {
      for (const auto& x : v.json["link"]) {
        if (x.is_number_integer()) named.push_back(x.get<std::int64_t>());
      }
    }
  }
  return stage_ids(named);
}

// Every member is staged and no link holds itself (an iterative walk: a
// chain of any depth is checked without recursion).
Status StagedAtoms::check_members() const {
  absl::flat_hash_map<std::int64_t, int> state;  // 1 visiting, 2 checked
  std::vector<std::pair<std::int64_t, std::size_t>> stack;
  for (const auto& [root, unused] : staged_) {
    if (state[root] == 2) continue;
    stack.assign(1, {root, 0});
    state[root] = 1;
    while (!stack.empty()) {
      auto& [id, next] = stack.back();
      const Atom& s = staged_.at(id);
      if (next == s.members.size()) {
        state[id] = 2;
        stack.pop_back();
        continue;
      }
      const std::int64_t m = s.members[next++];
      const std::int64_t holder = id;
      if (!staged_.contains(m)) {
        return bad("atom " + std::to_string(holder) + " holds atom " + std::to_string(m) + ", which is not stored");
      }
      int& ms = state[m];
      if (ms == 1) return bad("atom " + std::to_string(holder) + " holds itself");
      if (ms == 0) {
        ms = 1;
        stack.emplace_back(m, 0);
      }
    }
  }
  return Ok{};
}

// Each value a JSON object of one kind over staged atoms: {"stv":[s,c]},
// {"float":[...]}, {"string":[...]} or {"link":[stored ids]}.
Status StagedAtoms::check_values() {
  for (RawValue& rv : raw_) {
    if (!staged_.contains(rv.atom)) continue;  // a value of an atom deleted meanwhile
    const nlohmann::json& j = rv.json;
    bool ok = j.is_object() && j.size() == 1 && staged_.contains(rv.key);
    if (ok) {
      const std::string& kind = j.begin().key();
      const nlohmann::json& v = j.begin().value();
      auto all_of = [&](auto pred) { return std::all_of(v.begin(), v.end(), pred); };
      ok = v.is_array() &&
           (kind == "stv"      ? v.size() == 2 && v[0].is_number() && v[1].is_number()
            : kind == "float"  ? all_of([](const auto& x) { return x.is_number(); })
            : kind == "string" ? all_of([](const auto& x) { return x.is_string(); })
            : kind == "link"   ? all_of([&](const auto& x) {
                                 return x.is_number_integer() && staged_.contains(x.template get<std::int64_t>());
                               })
                               : false);
    }
    if (!ok) return bad("a value of atom " + std::to_string(rv.atom) + " is malformed or names a missing atom");
    values_.emplace_back(rv.atom, std::move(rv));
  }
  return Ok{};
}

Status StagedAtoms::check() {
  if (!why_.empty()) return bad(why_);
  if (Status s = check_members(); !s) return s;
  return check_values();
}

std::vector<std::int64_t> StagedAtoms::ids(std::optional<atomspace::Type> only) const {
  std::vector<std::int64_t> order;
  for (const auto& [id, s] : staged_) {
    if (!only || s.type == *only) order.push_back(id);
  }
  std::sort(order.begin(), order.end());
  return order;
}

// The atom of stored id `root`, made with its members first (an explicit
// stack: a chain of any depth is made without recursion).
Handle StagedAtoms::make(AtomSpace& space, std::int64_t root) {
  if (auto it = made_.find(root); it != made_.end()) return it->second;
  std::vector<std::pair<std::int64_t, std::size_t>> stack{{root, 0}};
  while (!stack.empty()) {
    const std::int64_t id = stack.back().first;
    const Atom& s = staged_.at(id);
    if (!s.node && stack.back().second < s.members.size()) {
      const std::int64_t m = s.members[stack.back().second++];
      if (!made_.contains(m)) stack.emplace_back(m, 0);
      continue;
    }
    Handle h;
    if (s.node) {
      Handle old = space.find_node(s.type, s.name);
      h = space.add_node(s.type, s.name);
      if (!old) added_.push_back(h);
    } else {
      std::vector<Handle> out;
      for (std::int64_t m : s.members) out.push_back(made_.at(m));
      Handle old = space.find_link(s.type, out);
      h = space.add_link(s.type, out);
      if (!old && h) added_.push_back(h);
    }
    made_.emplace(id, h);
    stack.pop_back();
  }
  return made_.at(root);
}

void StagedAtoms::set_values(AtomSpace& space, const std::vector<std::int64_t>& wanted, bool replace_values) {
  for (const auto& [id, h] : made_) {
    if (!h) continue;
    const Atom& s = staged_.at(id);
    if (s.tv) space.set_tv(h, *s.tv);
  }
  if (replace_values) {
    for (std::int64_t id : wanted) {
      Handle h = made_.at(id);
      if (!h) continue;
      for (Handle k : space.keys(h)) space.set_value(h, k, Value::none());
      space.set_tv(h, staged_.at(id).tv.value_or(TruthValue::default_tv()));
    }
  }
  for (auto& [atom, rv] : values_) {
    auto it = made_.find(atom);
    if (it == made_.end() || !it->second) continue;  // not of the type asked for
    Handle h = it->second;
    Handle key = make(space, rv.key);
    if (!key) continue;
    const std::string& kind = rv.json.begin().key();
    const nlohmann::json& v = rv.json.begin().value();
    Value val;
    if (kind == "stv") {
      val = Value::truth(TruthValue{v[0].get<double>(), v[1].get<double>()});
    } else if (kind == "float") {
      val = Value::float_value(v.get<std::vector<double>>());
    } else if (kind == "string") {
      val = Value::string_value(v.get<std::vector<std::string>>());
    } else {
      std::vector<Handle> items;
      for (const auto& x : v) items.push_back(make(space, x.get<std::int64_t>()));
      val = Value::link_value(std::move(items));
    }
    space.set_value(h, key, std::move(val));
  }
}

Result<std::vector<Handle>> StagedAtoms::add(AtomSpace& space, const std::vector<std::int64_t>& order,
                                             bool replace_values) {
  std::vector<Handle> result;
  try {
    for (std::int64_t id : order) result.push_back(make(space, id));
  } catch (const atomspace::AtomSpaceError& e) {
    // Undone when the space refuses an atom (e.g. a second definition of a
    // name in a store edited by hand).
    for (auto it = added_.rbegin(); it != added_.rend(); ++it) space.remove(*it, true);
    return bad(e.what()).error();
  }
  set_values(space, order, replace_values);
  return result;
}

}  // namespace atomplan::persist
