#include "persist/verbs.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "persist/store.h"

namespace atomplan::persist {

using atomspace::AtomSpace;
using atomspace::Handle;
using atomspace::Value;
namespace types = atomspace::types;

class StorageSession {
 public:
  struct Open {
    Handle node;
    std::unique_ptr<Store> store;
  };
  std::vector<Open> open;  // in the order opened

  Store* find(Handle node) {
    for (Open& o : open) {
      if (o.node == node) return o.store.get();
    }
    return nullptr;
  }
};

namespace {

using Args = std::span<const Value>;

// The storage types are not among types.h's named constants.
atomspace::Type storage_type(const char* name) { return *atomspace::TypeRegistry::instance().find(name); }
const atomspace::Type kStorageNode = storage_type("StorageNode");
const atomspace::Type kPostgresStorageNode = storage_type("PostgresStorageNode");

bool is_storage_node(const AtomSpace& space, const Value& v) {
  return v.is_atom() && atomspace::TypeRegistry::instance().is_a(space.type(v.atom), kStorageNode);
}

// The store a verb acts on: its last argument if that is a storage node
// (removed from `args`), else the first one opened.
Result<Store*> target(StorageSession& session, const AtomSpace& space, Args& args, const char* verb) {
  if (!args.empty() && is_storage_node(space, args.back())) {
    Handle n = args.back().atom;
    args = args.first(args.size() - 1);
    if (Store* s = session.find(n)) return s;
    return Error{std::string(verb) + ": the storage node " + std::string(space.name(n)) +
                 " is not open (cog-open it first)"};
  }
  if (session.open.empty()) return Error{std::string(verb) + ": no storage is open (cog-open a StorageNode first)"};
  return session.open.front().store.get();
}

Result<Handle> one_atom(Args args, const char* usage) {
  if (args.size() != 1 || !args[0].is_atom()) return Error{std::string("usage: ") + usage};
  return args[0].atom;
}

Result<atomspace::Type> type_arg(const AtomSpace& space, const Value& v) {
  std::string name;
  if (v.kind == Value::Kind::kStringValue && v.strings.size() == 1) {
    name = v.strings[0];
  } else if (v.is_atom() && space.type(v.atom) == types::kTypeNode) {
    name = space.name(v.atom);
  } else {
    return Error{"expected a type, as 'ConceptNode or (Type \"ConceptNode\")"};
  }
  auto t = atomspace::TypeRegistry::instance().find(name);
  if (!t) return Error{"unknown atom type '" + name + "'"};
  return *t;
}

// (cog-open ...)
Result<Value> cog_open(StorageSession& s, AtomSpace& space, Args a, const char*) {
  if (a.size() != 1 || !is_storage_node(space, a[0])) return Error{"usage: (cog-open STORAGE-NODE)"};
  Handle n = a[0].atom;
  if (s.find(n)) return Error{"the storage node " + std::string(space.name(n)) + " is already open"};
  if (space.type(n) == kStorageNode)
    return Error{"StorageNode is abstract: use SQLiteStorageNode or PostgresStorageNode"};
  std::string url(space.name(n));
  const bool pg_node = space.type(n) == kPostgresStorageNode;
  // An OpenCog script's RocksStorageNode URL, the node's type changed:
  // the SQLite file at the same path.
  if (!pg_node && url.rfind("rocks://", 0) == 0) url = "sqlite://" + url.substr(8);
  const bool pg_url = url.rfind("postgres", 0) == 0;
  if (pg_node != pg_url) {
    return Error{std::string(atomspace::type_name(space.type(n))) + " needs a " +
                 (pg_node ? "postgresql://" : "sqlite://") + " URL, not '" + url + "'"};
  }
  auto store = Store::open(url);
  if (!store) return store.error();
  s.open.push_back({n, std::move(store.value())});
  return Value::truth(atomspace::TruthValue::true_tv());
}

// (cog-close ...)
Result<Value> cog_close(StorageSession& s, AtomSpace& space, Args a, const char*) {
  if (a.size() != 1 || !is_storage_node(space, a[0])) return Error{"usage: (cog-close STORAGE-NODE)"};
  for (auto it = s.open.begin(); it != s.open.end(); ++it) {
    if (it->node == a[0].atom) {
      s.open.erase(it);
      return Value::truth(atomspace::TruthValue::true_tv());
    }
  }
  return Error{"the storage node " + std::string(space.name(a[0].atom)) + " is not open"};
}

// (cog-connected? ...)
Result<Value> cog_connected_p(StorageSession& s, AtomSpace& space, Args a, const char*) {
  if (a.size() != 1 || !is_storage_node(space, a[0])) return Error{"usage: (cog-connected? STORAGE-NODE)"};
  return Value::truth(s.find(a[0].atom) ? atomspace::TruthValue::true_tv() : atomspace::TruthValue::false_tv());
}

// (cog-storage-node): the first open storage, or nothing.
Result<Value> cog_storage_node(StorageSession& s, AtomSpace&, Args a, const char*) {
  if (!a.empty()) return Error{"usage: (cog-storage-node)"};
  return s.open.empty() ? Value::none() : Value::of(s.open.front().node);
}

// (store-atom ...)
Result<Value> store_atom(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  auto h = one_atom(a, "(store-atom ATOM [STORAGE])");
  if (!h) return h.error();
  if (Status r = st.value()->store_atom(space, h.value()); !r) return r.error();
  return Value::of(h.value());
}

// (store-value ...)
Result<Value> store_value(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  if (a.size() != 2 || !a[0].is_atom() || !a[1].is_atom()) return Error{"usage: (store-value ATOM KEY [STORAGE])"};
  if (Status r = st.value()->store_value(space, a[0].atom, a[1].atom); !r) return r.error();
  return Value::of(a[0].atom);
}

// (fetch-atom ...)
Result<Value> fetch_atom(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  auto h = one_atom(a, "(fetch-atom ATOM [STORAGE])");
  if (!h) return h.error();
  auto r = st.value()->fetch_atom(space, h.value());
  if (!r) return r.error();
  return Value::of(h.value());
}

// (fetch-value ...)
Result<Value> fetch_value(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  if (a.size() != 2 || !a[0].is_atom() || !a[1].is_atom()) return Error{"usage: (fetch-value ATOM KEY [STORAGE])"};
  // The stored values of the atom, of which the one at KEY is kept.
  std::vector<std::pair<Handle, Value>> others;
  for (Handle k : space.keys(a[0].atom)) {
    if (k != a[1].atom) others.emplace_back(k, space.value(a[0].atom, k));
  }
  atomspace::TruthValue tv = space.tv(a[0].atom);
  auto r = st.value()->fetch_atom(space, a[0].atom);
  if (!r) return r.error();
  Value fetched = space.value(a[0].atom, a[1].atom);
  for (Handle k : space.keys(a[0].atom)) space.set_value(a[0].atom, k, Value::none());
  for (auto& [k, val] : others) space.set_value(a[0].atom, k, val);
  space.set_value(a[0].atom, a[1].atom, fetched);
  space.set_tv(a[0].atom, tv);
  return Value::of(a[0].atom);
}

// (load-atomspace ...)
Result<Value> load_atomspace(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  if (!a.empty()) return Error{"usage: (load-atomspace [STORAGE])"};
  auto r = st.value()->load_atomspace(space);
  if (!r) return r.error();
  return Value::none();
}

// (load-atoms-of-type ...)
Result<Value> load_atoms_of_type(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  if (a.size() != 1) return Error{"usage: (load-atoms-of-type TYPE [STORAGE])"};
  auto t = type_arg(space, a[0]);
  if (!t) return t.error();
  auto r = st.value()->load_atomspace(space, t.value());
  if (!r) return r.error();
  return Value::none();
}

// (store-atomspace ...)
Result<Value> store_atomspace(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  if (!a.empty()) return Error{"usage: (store-atomspace [STORAGE])"};
  auto r = st.value()->store_atomspace(space);
  if (!r) return r.error();
  return Value::none();
}

// (barrier ...)
Result<Value> barrier(StorageSession& s, AtomSpace& space, Args a, const char* v) {
  // Every write is committed before its verb returns: nothing is queued.
  if (!a.empty() && !(a.size() == 1 && is_storage_node(space, a[0]))) return Error{"usage: (barrier [STORAGE])"};
  if (auto st = target(s, space, a, v); !st) return st.error();
  return Value::none();
}

// (fetch-incoming-set ATOM [STORAGE]) and (fetch-incoming-by-type ATOM TYPE [STORAGE]).
Result<Value> fetch_incoming(StorageSession& s, AtomSpace& space, Args a, const char* v, bool by_type) {
  auto st = target(s, space, a, v);
  if (!st) return st.error();
  if (a.size() != (by_type ? 2U : 1U) || !a[0].is_atom()) {
    return Error{by_type ? "usage: (fetch-incoming-by-type ATOM TYPE [STORAGE])"
                         : "usage: (fetch-incoming-set ATOM [STORAGE])"};
  }
  std::optional<atomspace::Type> type;
  if (by_type) {
    auto t = type_arg(space, a[1]);
    if (!t) return t.error();
    type = t.value();
  }
  auto r = st.value()->fetch_incoming_set(space, a[0].atom, type);
  if (!r) return r.error();
  return Value::of(a[0].atom);
}

// (cog-delete! ATOM [STORAGE]) and (cog-delete-recursive! ATOM [STORAGE]).
Result<Value> cog_delete(StorageSession& s, AtomSpace& space, Args a, bool recursive) {
  // As OpenCog's: from the atomspace and from the open storage; #f when
  // other atoms still hold it (and recursive is not asked for).
  Store* st = nullptr;
  if (!a.empty() && is_storage_node(space, a.back()) && a.size() == 2) {
    st = s.find(a.back().atom);
    a = a.first(1);
  } else if (!s.open.empty()) {
    st = s.open.front().store.get();
  }
  if (a.size() != 1 || !a[0].is_atom()) {
    return Error{recursive ? "usage: (cog-delete-recursive! ATOM [STORAGE])" : "usage: (cog-delete! ATOM [STORAGE])"};
  }
  Handle h = a[0].atom;
  bool in_space = space.contains(h);
  if (in_space && !recursive && !space.incoming(h).empty()) return Value::truth(atomspace::TruthValue::false_tv());
  if (st != nullptr) {
    auto r = st->remove(space, h, recursive);
    if (!r) return r.error();
    if (!r.value()) return Value::truth(atomspace::TruthValue::false_tv());  // held by stored links
  }
  bool removed = space.remove(h, recursive) || !in_space;
  return Value::truth(removed ? atomspace::TruthValue::true_tv() : atomspace::TruthValue::false_tv());
}
}  // namespace

std::shared_ptr<StorageSession> install_storage_verbs(atomese::Evaluator& ev) {
  auto session = std::make_shared<StorageSession>();
  using Verb = Result<Value> (*)(StorageSession&, AtomSpace&, Args, const char*);
  static const std::pair<const char*, Verb> kVerbs[] = {
      {"cog-open", cog_open},
      {"cog-close", cog_close},
      {"cog-connected?", cog_connected_p},
      {"cog-storage-node", cog_storage_node},
      {"store-atom", store_atom},
      {"store-value", store_value},
      {"fetch-atom", fetch_atom},
      {"fetch-value", fetch_value},
      {"load-atomspace", load_atomspace},
      {"load-atoms-of-type", load_atoms_of_type},
      {"store-atomspace", store_atomspace},
      {"barrier", barrier},
      {"fetch-incoming-set",
       [](StorageSession& s, AtomSpace& sp, Args a, const char* v) { return fetch_incoming(s, sp, a, v, false); }},
      {"fetch-incoming-by-type",
       [](StorageSession& s, AtomSpace& sp, Args a, const char* v) { return fetch_incoming(s, sp, a, v, true); }},
      {"cog-delete!",
       [](StorageSession& s, AtomSpace& sp, Args a, const char*) { return cog_delete(s, sp, a, false); }},
      {"cog-delete-recursive!",
       [](StorageSession& s, AtomSpace& sp, Args a, const char*) { return cog_delete(s, sp, a, true); }},
  };
  for (const auto& [name, f] : kVerbs) {
    ev.define_primitive(name, [session, f = f, name = name](AtomSpace& space, Args args) -> Result<Value> {
      return f(*session, space, args, name);
    });
  }
  return session;
}

}  // namespace atomplan::persist
