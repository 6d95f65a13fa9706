#include "query/put.h"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "atomese/writer.h"
#include "query/executor.h"
#include "query/pattern.h"

#include <absl/container/flat_hash_map.h>

namespace atomplan::query {
namespace {

namespace types = atomspace::types;
using atomspace::Type;

Error bad(const AtomView& v, const std::string& msg, Handle h) { return Error{msg + ": " + atomese::write_compact(v, h)}; }

bool is_query(Type t) { return t == types::kGetLink || t == types::kBindLink || t == types::kPutLink; }

// A link made as OpenCog's createLink makes one: interned in the family's
// table, in no space (so that a later query does not meet it), with the
// members of an unordered link in canonical order.
Handle free_link(AtomSpace& space, Type t, std::vector<Handle> out) {
  space.canonicalize(t, out);
  return space.shared_table().intern_link(t, out);
}

// What a PutLink's variables are bound in: the body to substitute into, its
// variables in OpenCog's order, the declaration they come from, and whether
// the body was a LambdaLink (only a LambdaLink's variables stay bound when a
// value is itself a variable).
struct Scope {
  Handle decl;
  Handle body;
  Pattern pattern;
  bool lambda = false;
};

Result<Scope> scope_of(AtomSpace& space, Handle decl, Handle body, Handle values) {
  const Type bt = space.type(body);
  if (bt == types::kDefinedSchemaNode || bt == types::kDefinedPredicateNode) {
    Handle def = space.definition(body);
    if (!def || space.type(def) != types::kLambdaLink) return bad(space, "PutLink expects a LambdaLink for", body);
    body = def;
  } else if (bt == types::kPutLink) {
    Result<Handle> inner = reduce_put(space, body);
    if (!inner) return inner.error();
    if (!inner.value()) return bad(space, "PutLink body reduced to nothing", body);
    body = inner.value();
  }
  Scope s;
  if (space.type(body) == types::kLambdaLink) {
    auto lo = space.outgoing(body);
    if (lo.size() == 2) {
      decl = lo[0];
      body = lo[1];
    } else if (lo.size() == 1) {
      body = lo[0];
    } else {
      return bad(space, "a LambdaLink takes [variables] body", body);
    }
    s.lambda = true;
  }
  Result<Pattern> p = Pattern::variables_only(space, decl, body, std::span<const Handle>(&values, 1));
  if (!p) return p.error();
  s.decl = decl;
  s.body = body;
  s.pattern = std::move(p.value());
  return s;
}

// The atom that declares `var` in `decl` (a VariableNode, or its
// TypedVariableLink), or `var` itself.
Handle declaration_of(const AtomSpace& space, Handle decl, Handle var) {
  if (!decl) return var;
  if (decl == var) return decl;
  const Type t = space.type(decl);
  if (t == types::kTypedVariableLink) return space.outgoing(decl)[0] == var ? decl : Handle();
  if (t == types::kVariableList || t == types::kVariableSet) {
    for (Handle d : space.outgoing(decl)) {
      if (Handle found = declaration_of(space, d, var); found && found != var) return found;
      if (d == var) return d;
    }
  }
  return var;
}

// A value's atom for an argument list: executed if it is a query; a SetLink
// of one member unwrapped (as OpenCog does, to take a GetLink's result).
Result<Handle> expand(AtomSpace& space, Handle arg) {
  if (is_query(space.type(arg))) {
    Result<Value> v = execute(space, arg);
    if (!v) return v.error();
    if (!v->is_atom()) return bad(space, "a PutLink value did not give an atom", arg);
    arg = v->atom;
  }
  if (space.type(arg) == types::kSetLink) {
    auto members = space.outgoing(arg);
    if (members.size() == 1) return members[0];
    if (members.empty()) return bad(space, "cannot put the empty set", arg);
  }
  return arg;
}

// The body with `seq` put in place of the scope's variables (OpenCog's beta
// reduction); nullopt when a value has the wrong type. A value that is a
// variable renames the LambdaLink's variable, which stays bound.
Result<std::optional<Handle>> beta_reduce(AtomSpace& space, const Scope& s, const std::vector<Handle>& seq) {
  const auto& vars = s.pattern.variables();
  if (seq.size() != vars.size()) {
    return Error{"PutLink needs " + std::to_string(vars.size()) + " values, and has " + std::to_string(seq.size())};
  }
  absl::flat_hash_map<Handle, Handle> values;
  std::vector<Handle> still_bound;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Variable& v = vars[i];
    const bool variable_value = space.type(seq[i]) == types::kVariableNode;
    values[v.atom] = seq[i];
    if (variable_value && s.lambda) {
      Handle d = declaration_of(space, s.decl, v.atom);
      if (d != v.atom && space.type(d) == types::kTypedVariableLink) {
        d = free_link(space, types::kTypedVariableLink, {seq[i], space.outgoing(d)[1]});
      } else {
        d = seq[i];
      }
      still_bound.push_back(d);
      continue;
    }
    if (v.typed && std::find(v.types.begin(), v.types.end(), space.type(seq[i])) == v.types.end()) {
      return std::optional<Handle>();  // OpenCog leaves an argument of the wrong type out
    }
  }
  Handle r = substitute_free(space, s.body, values);
  if (still_bound.empty()) return std::optional<Handle>(r);
  Handle decl = still_bound.size() == 1 ? still_bound[0] : free_link(space, types::kVariableList, still_bound);
  return std::optional<Handle>(free_link(space, types::kLambdaLink, {decl, r}));
}

// PutLink::do_reduce: the values applied to the body.
Result<Handle> do_reduce(AtomSpace& space, Handle put) {
  // A copy: executing the values adds atoms, which may move the table's storage.
  const std::vector<Handle> out(space.outgoing(put).begin(), space.outgoing(put).end());
  if (out.size() != 2 && out.size() != 3) return bad(space, "PutLink takes [variables] body values", put);
  Handle args = out.back();
  if (is_query(space.type(args))) {  // the values computed first
    Result<Value> computed = execute(space, args);
    if (!computed) return computed.error();
    if (!computed->is_atom()) return bad(space, "PutLink values did not give an atom", args);
    args = computed->atom;
  }
  Result<Scope> s = scope_of(space, out.size() == 3 ? out[0] : Handle(), out[out.size() - 2], args);
  if (!s) return s.error();
  const std::size_t n = s->pattern.variables().size();
  const Type at = space.type(args);
  auto one = [&](std::vector<Handle> seq) -> Result<std::optional<Handle>> { return beta_reduce(space, *s, seq); };
  if (at != types::kSetLink) {
    std::vector<Handle> seq{args};
    if (n != 1) {
      if (at != types::kListLink) return bad(space, "PutLink needs " + std::to_string(n) + " values (a ListLink) for", args);
      seq.clear();
      const std::vector<Handle> members(space.outgoing(args).begin(), space.outgoing(args).end());
      for (Handle a : members) {  // a copy: expanding may add atoms
        Result<Handle> e = expand(space, a);
        if (!e) return e.error();
        seq.push_back(e.value());
      }
    }
    Result<std::optional<Handle>> r = one(seq);
    if (!r) return r.error();
    return r.value() ? *r.value() : Handle();
  }
  // A SetLink of values: the body applied to each, a SetLink of the results.
  std::vector<Handle> results;
  const std::size_t count = space.outgoing(args).size();
  for (std::size_t i = 0; i < count; ++i) {
    const Handle m = space.outgoing(args)[i];
    std::vector<Handle> seq{m};
    if (n != 1) {
      if (space.type(m) != types::kListLink) return bad(space, "PutLink needs " + std::to_string(n) + " values (a ListLink) for", m);
      seq.assign(space.outgoing(m).begin(), space.outgoing(m).end());
    }
    Result<std::optional<Handle>> r = one(seq);
    if (!r) return r.error();
    if (r.value() && *r.value()) results.push_back(*r.value());
  }
  return free_link(space, types::kSetLink, std::move(results));
}

}  // namespace

Handle add_made(AtomSpace& space, Handle h) {
  if (!h || space.contains(h)) return h;
  if (space.is_node(h)) return space.add(h);
  std::vector<Handle> out;
  const std::size_t arity = space.outgoing(h).size();
  for (std::size_t i = 0; i < arity; ++i) out.push_back(add_made(space, space.outgoing(h)[i]));
  return space.add_link(space.type(h), out);
}

Handle substitute_free(AtomSpace& space, Handle term, const absl::flat_hash_map<Handle, Handle>& values) {
  if (auto it = values.find(term); it != values.end()) return it->second;
  if (space.is_node(term) || !space.table().has_variables(term)) return term;
  const Type t = space.type(term);
  if (t == types::kQuoteLink) return term;
  std::vector<Handle> out;
  const std::size_t arity = space.outgoing(term).size();
  for (std::size_t i = 0; i < arity; ++i) out.push_back(substitute_free(space, space.outgoing(term)[i], values));
  return free_link(space, t, std::move(out));
}

Result<Handle> execute_inside(AtomSpace& space, Handle h) {
  if (space.is_node(h)) return h;
  const Type t = space.type(h);
  if (t == types::kQuoteLink) return h;
  if (t == types::kPutLink) return reduce_put(space, h);
  if (t == types::kGetLink || t == types::kBindLink) {
    Result<Value> v = execute(space, h);
    if (!v) return v.error();
    return v->is_atom() ? v->atom : h;
  }
  if (t == types::kDeleteLink) {
    // A closed DeleteLink deletes its atoms and leaves nothing in its place.
    if (space.table().has_variables(h)) return h;
    const std::vector<Handle> targets(space.outgoing(h).begin(), space.outgoing(h).end());
    for (Handle target : targets) space.remove(target, true);
    return Handle();
  }
  std::vector<Handle> members;
  bool changed = false;
  // By index: adding atoms may move the table's outgoing storage.
  const std::size_t arity = space.outgoing(h).size();
  for (std::size_t i = 0; i < arity; ++i) {
    const Handle o = space.outgoing(h)[i];
    Result<Handle> r = execute_inside(space, o);
    if (!r) return r.error();
    if (!r.value()) {
      changed = true;
      continue;
    }
    changed = changed || r.value() != o;
    members.push_back(r.value());
  }
  return changed ? free_link(space, t, std::move(members)) : h;
}

Result<Handle> reduce_put(AtomSpace& space, Handle put) {
  // A reduction runs queries, whose results may hold PutLinks that run the
  // same queries again: the nesting is bounded, never the stack.
  static thread_local int depth = 0;
  constexpr int kMaxDepth = 200;
  if (depth >= kMaxDepth) {
    return bad(space, "PutLink reductions nest deeper than " + std::to_string(kMaxDepth) + " levels", put);
  }
  ++depth;
  struct Leave {
    ~Leave() { --depth; }
  } leave;
  Result<Handle> reduced = do_reduce(space, put);
  if (!reduced || !reduced.value()) return reduced;
  return execute_inside(space, reduced.value());
}

}  // namespace atomplan::query
