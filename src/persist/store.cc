#include "persist/store.h"

#include "persist/store_read.h"

#include <algorithm>
#include <charconv>
#include <set>

#include <absl/container/flat_hash_map.h>
#include <nlohmann/json.hpp>

namespace atomplan::persist {

using atomspace::AtomSpace;
using atomspace::Handle;
using atomspace::TruthValue;
using atomspace::Type;
using atomspace::TypeRegistry;
using atomspace::Value;

namespace {

constexpr const char* kFormat = "atomplan-kb";

// Schema version 1. Links' bodies are their members' ids; an unordered
// link's in increasing order, so that its body is one whatever the order in
// memory.
constexpr const char* kSqliteSchema = R"sql(
CREATE TABLE atomplan_meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE atoms(id INTEGER PRIMARY KEY, type TEXT NOT NULL, body TEXT NOT NULL,
                   strength REAL, confidence REAL, UNIQUE(type, body));
CREATE TABLE incoming(target INTEGER NOT NULL, link INTEGER NOT NULL, PRIMARY KEY(target, link)) WITHOUT ROWID;
CREATE TABLE atom_values(atom INTEGER NOT NULL, key INTEGER NOT NULL, value TEXT NOT NULL,
                         PRIMARY KEY(atom, key)) WITHOUT ROWID;
CREATE TABLE lesson_plans(task_key TEXT PRIMARY KEY, domain TEXT NOT NULL, summary TEXT NOT NULL, names TEXT NOT NULL,
                          plan TEXT NOT NULL, length INTEGER NOT NULL, learnt_at REAL NOT NULL,
                          learnt_by TEXT NOT NULL, uses INTEGER NOT NULL DEFAULT 0, used_at REAL);
CREATE TABLE lesson_outcomes(id INTEGER PRIMARY KEY, at REAL NOT NULL, agent TEXT NOT NULL, action TEXT NOT NULL,
                             object TEXT NOT NULL, step TEXT NOT NULL, outcome TEXT NOT NULL, message TEXT NOT NULL);
CREATE INDEX lesson_outcomes_object ON lesson_outcomes(object, action);
)sql";

constexpr const char* kPostgresSchema = R"sql(
CREATE TABLE atomplan_meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE atoms(id BIGSERIAL PRIMARY KEY, type TEXT NOT NULL, body TEXT NOT NULL,
                   strength DOUBLE PRECISION, confidence DOUBLE PRECISION);
CREATE UNIQUE INDEX atoms_content ON atoms(type, md5(body));
CREATE TABLE incoming(target BIGINT NOT NULL, link BIGINT NOT NULL, PRIMARY KEY(target, link));
CREATE TABLE atom_values(atom BIGINT NOT NULL, key BIGINT NOT NULL, value TEXT NOT NULL, PRIMARY KEY(atom, key));
CREATE TABLE lesson_plans(task_key TEXT PRIMARY KEY, domain TEXT NOT NULL, summary TEXT NOT NULL, names TEXT NOT NULL,
                          plan TEXT NOT NULL, length BIGINT NOT NULL, learnt_at DOUBLE PRECISION NOT NULL,
                          learnt_by TEXT NOT NULL, uses BIGINT NOT NULL DEFAULT 0, used_at DOUBLE PRECISION);
CREATE TABLE lesson_outcomes(id BIGSERIAL PRIMARY KEY, at DOUBLE PRECISION NOT NULL, agent TEXT NOT NULL,
                             action TEXT NOT NULL, object TEXT NOT NULL, step TEXT NOT NULL, outcome TEXT NOT NULL,
                             message TEXT NOT NULL);
CREATE INDEX lesson_outcomes_object ON lesson_outcomes(object, action);
)sql";

std::string bad(const std::string& url, const std::string& why) {
  return "the knowledge base " + url + " has bad content: " + why + "; nothing was read";
}

// A value as JSON: {"stv":[s,c]}, {"float":[...]}, {"string":[...]} or
// {"link":[stored ids]}.
// A truth value's columns: NULL for the default one.
SqlValue strength_of(TruthValue tv) { return tv.is_default() ? SqlValue{} : SqlValue{tv.strength}; }
SqlValue confidence_of(TruthValue tv) { return tv.is_default() ? SqlValue{} : SqlValue{tv.confidence}; }

}  // namespace

struct Store::Statements {
  std::unique_ptr<Statement> find, set_tv, insert_new, edge, get, all, incoming, values_of, all_values, put_value,
      drop_value, drop_values, drop_atom, drop_edges, count;
};

Store::Store(std::string url, std::unique_ptr<Database> db) : url_(std::move(url)), db_(std::move(db)) {}
Store::~Store() = default;

Result<std::unique_ptr<Store>> Store::open(const std::string& url, StoreOptions options) {
  std::unique_ptr<Database> db;
  auto starts = [&](std::string_view p) { return url.compare(0, p.size(), p) == 0; };
  if (starts("sqlite://")) {
    std::string path = url.substr(9);
    bool sync_full = false;
    if (auto q = path.find('?'); q != std::string::npos) {
      std::string query = path.substr(q + 1);
      path.resize(q);
      if (query == "sync=full") {
        sync_full = true;
      } else if (query != "sync=normal") {
        return Error{"unknown option '" + query + "' in " + url + " (sync=full or sync=normal)"};
      }
    }
    if (path.empty()) return Error{"no file in " + url + " (sqlite:///absolute/path.db or sqlite://relative.db)"};
    auto d = open_sqlite(path, options.busy_ms, sync_full);
    if (!d) return d.error();
    db = std::move(d.value());
  } else if (starts("postgresql://") || starts("postgres://")) {
    auto d = open_postgres(url);
    if (!d) return d.error();
    db = std::move(d.value());
  } else {
    return Error{"unknown knowledge base URL '" + url +
                 "': use sqlite:///path/kb.db or postgresql://[user@]host[:port]/database"};
  }
  std::unique_ptr<Store> s(new Store(url, std::move(db)));
  if (Status st = s->init_schema(); !st) return st.error();
  return s;
}

Status Store::init_schema() {
  Transaction t(*this, true);
  if (!t.status()) return t.status();
  const bool pg = db_->backend() == Backend::kPostgres;
  std::set<std::string> tables;
  {
    auto q = db_->prepare(pg ? "SELECT tablename FROM pg_tables WHERE schemaname = current_schema()"
                             : "SELECT name FROM sqlite_master WHERE type = 'table'");
    if (!q) return Error{"cannot read the knowledge base " + url_ + ": " + q.error().message};
    if (Status s = q.value()->run({}, [&](const Row& r) { tables.emplace(r.text(0)); }); !s) {
      return Error{"cannot read the knowledge base " + url_ + ": " + s.error().message};
    }
  }
  if (tables.empty()) {
    if (Status s = db_->exec(pg ? kPostgresSchema : kSqliteSchema); !s) return s;
    if (Status s = db_->exec("INSERT INTO atomplan_meta VALUES ('format', '" + std::string(kFormat) +
                             "'), ('version', '" + std::to_string(kStoreVersion) + "')");
        !s) {
      return s;
    }
  } else {
    if (!tables.contains("atomplan_meta")) {
      return Error{"the knowledge base " + url_ + " is not atomplan's: it holds other tables (" + *tables.begin() +
                   ", ...); nothing was read"};
    }
    std::string format, version;
    auto q = db_->prepare("SELECT key, value FROM atomplan_meta");
    if (!q) return q.error();
    if (Status s = q.value()->run({}, [&](const Row& r) {
          if (r.text(0) == "format") format = r.text(1);
          if (r.text(0) == "version") version = r.text(1);
        });
        !s) {
      return s;
    }
    if (format != kFormat) return Error{bad(url_, "its format is '" + format + "', not '" + kFormat + "'")};
    if (version != std::to_string(kStoreVersion)) {
      return Error{"the knowledge base " + url_ + " was written by another version of atomplan (store version " +
                   version + "); this one reads version " + std::to_string(kStoreVersion) + "; nothing was read"};
    }
    for (const char* needed : {"atoms", "incoming", "atom_values", "lesson_plans", "lesson_outcomes"}) {
      if (!tables.contains(needed)) return Error{bad(url_, std::string("its table '") + needed + "' is missing")};
    }
  }
  st_ = std::make_unique<Statements>();
  auto prep = [&](std::unique_ptr<Statement>& slot, const std::string& sql) -> Status {
    auto p = db_->prepare(sql);
    if (!p) return p.error();
    slot = std::move(p.value());
    return Ok{};
  };
  const std::string match = pg ? "type = $1 AND md5(body) = md5($2) AND body = $2" : "type = $1 AND body = $2";
  for (auto [slot, sql] : std::initializer_list<std::pair<std::unique_ptr<Statement>*, std::string>>{
           {&st_->find, "SELECT id FROM atoms WHERE " + match},
           {&st_->set_tv, "UPDATE atoms SET strength = $1, confidence = $2 WHERE id = $3"},
           {&st_->insert_new, "INSERT INTO atoms(type, body, strength, confidence) VALUES ($1, $2, $3, $4) ON "
                              "CONFLICT DO NOTHING RETURNING id"},
           {&st_->edge, "INSERT INTO incoming(target, link) VALUES ($1, $2) ON CONFLICT DO NOTHING"},
           {&st_->get, "SELECT type, body, strength, confidence FROM atoms WHERE id = $1"},
           {&st_->all, "SELECT type, body, strength, confidence, id FROM atoms ORDER BY id"},  // get's columns, then id
           {&st_->incoming, "SELECT link FROM incoming WHERE target = $1 ORDER BY link"},
           {&st_->values_of, "SELECT key, value FROM atom_values WHERE atom = $1"},
           {&st_->all_values, "SELECT atom, key, value FROM atom_values"},
           {&st_->put_value, "INSERT INTO atom_values(atom, key, value) VALUES ($1, $2, $3) ON CONFLICT (atom, key) "
                             "DO UPDATE SET value = excluded.value"},
           {&st_->drop_value, "DELETE FROM atom_values WHERE atom = $1 AND key = $2"},
           {&st_->drop_values, "DELETE FROM atom_values WHERE atom = $1"},
           {&st_->drop_atom, "DELETE FROM atoms WHERE id = $1"},
           {&st_->drop_edges, "DELETE FROM incoming WHERE link = $1"},
           {&st_->count, "SELECT count(*) FROM atoms"},
       }) {
    if (Status s = prep(*slot, sql); !s) return s;
  }
  return t.commit();
}

Store::Transaction::Transaction(Store& store, bool write) : store_(store) {
  if (store_.depth_++ > 0) return;
  outer_ = true;
  store_.forget_ids();
  status_ = store_.db_->begin(write);
  if (!status_) done_ = true;
}

Store::Transaction::~Transaction() {
  --store_.depth_;
  if (outer_ && !done_) store_.db_->rollback();
  if (outer_) store_.forget_ids();
}

Status Store::Transaction::commit() {
  if (!status_) return status_;
  if (!outer_ || done_) return Ok{};
  done_ = true;
  Status s = store_.db_->commit();
  if (!s) store_.db_->rollback();
  return s;
}

void Store::forget_ids() {
  ids_.clear();
  ids_owner_.reset();
}

Result<std::int64_t> Store::id_of(const AtomSpace& space, Handle h, bool create) {
  if (ids_owner_.lock() != space.shared_table_ptr()) {
    // Another family of spaces (a table at a freed one's address is another
    // table: the weak pointer tells them apart).
    ids_.clear();
    ids_owner_ = space.shared_table_ptr();
  }
  if (h.id < ids_.size() && ids_[h.id] != 0) return ids_[h.id];
  const auto& reg = TypeRegistry::instance();
  std::string body;
  if (space.is_node(h)) {
    body = space.name(h);
  } else {
    std::vector<Handle> members(space.outgoing(h).begin(), space.outgoing(h).end());
    std::vector<std::int64_t> ids;
    for (Handle m : members) {
      auto id = id_of(space, m, create);
      if (!id) return id;
      if (id.value() == 0) return std::int64_t{0};
      ids.push_back(id.value());
    }
    if (reg.is_unordered(space.type(h))) std::sort(ids.begin(), ids.end());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (i > 0) body += ' ';
      body += std::to_string(ids[i]);
    }
  }
  const std::string type = reg.name(space.type(h));
  std::int64_t id = 0;
  bool fresh = false;
  if (create) {
    // Inserted if new (the common case when storing), else found.
    const SqlValue params[] = {type, body, strength_of(space.tv(h)), confidence_of(space.tv(h))};
    if (Status st = st_->insert_new->run(params, [&](const Row& r) { id = r.integer(0); }); !st) {
      return st.error();
    }
    fresh = id != 0;
  }
  if (id == 0) {
    if (Status s = st_->find->run({type, body}, [&](const Row& r) { id = r.integer(0); }); !s) return s.error();
  }
  if (fresh) {
    if (!space.is_node(h)) {
      std::vector<Handle> members(space.outgoing(h).begin(), space.outgoing(h).end());
      for (Handle m : members) {
        if (Status st = st_->edge->run({ids_[m.id], id}); !st) return st.error();
      }
    }
    if (Status st = write_values(space, h, id); !st) return st.error();
  }
  if (id != 0) {
    if (ids_.size() <= h.id) ids_.resize(std::max<std::size_t>(h.id + 1, ids_.size() * 2), 0);
    ids_[h.id] = id;
  }
  return id;
}

Status Store::write_value(const AtomSpace& space, Handle h, std::int64_t id, Handle key) {
  Value v = space.value(h, key);
  nlohmann::json j;
  switch (v.kind) {
    case Value::Kind::kTruthValue: j["stv"] = {v.tv.strength, v.tv.confidence}; break;
    case Value::Kind::kFloatValue: j["float"] = v.floats; break;
    case Value::Kind::kStringValue: j["string"] = v.strings; break;
    case Value::Kind::kLinkValue: {
      j["link"] = nlohmann::json::array();
      for (Handle m : v.items) {
        auto mid = id_of(space, m, true);
        if (!mid) return mid.error();
        j["link"].push_back(mid.value());
      }
      break;
    }
    default: return Ok{};  // not kept on atoms
  }
  auto k = id_of(space, key, true);
  if (!k) return k.error();
  return st_->put_value->run({id, k.value(), j.dump()});
}

Status Store::write_values(const AtomSpace& space, Handle h, std::int64_t id) {
  for (Handle key : space.keys(h)) {
    if (Status s = write_value(space, h, id, key); !s) return s;
  }
  return Ok{};
}

Status Store::write_atom_data(const AtomSpace& space, Handle h, std::int64_t id) {
  const SqlValue params[] = {strength_of(space.tv(h)), confidence_of(space.tv(h)), id};
  if (Status st = st_->set_tv->run(params); !st) return st;
  if (Status st = st_->drop_values->run({id}); !st) return st;
  return write_values(space, h, id);
}

Status Store::store_atom(const AtomSpace& space, Handle h) {
  if (!space.contains(h)) return Error{"store-atom: the atom is not in the atomspace"};
  Transaction t(*this, true);
  if (!t.status()) return t.status();
  // The atom and its members (new ones with their values); then the atom's
  // truth value and values replace the stored ones.
  auto r = id_of(space, h, true);
  if (!r) return r.error();
  const std::int64_t id = r.value();
  if (Status st = write_atom_data(space, h, id); !st) return st;
  // A closed StateLink replaces the stored StateLinks of its key, as in memory.
  if (space.type(h) == atomspace::types::kStateLink && !space.table().has_variables(h) &&
      space.outgoing(h).size() == 2) {
    auto key = id_of(space, space.outgoing(h)[0], false);
    if (!key) return key.error();
    std::vector<std::int64_t> links;
    if (Status st = st_->incoming->run({key.value()}, [&](const Row& row) { links.push_back(row.integer(0)); });
        !st) {
      return st;
    }
    const std::string prefix = std::to_string(key.value()) + " ";
    for (std::int64_t l : links) {
      if (l == id) continue;
      std::string ltype, lbody;
      if (Status st = st_->get->run({l}, [&](const Row& row) {
            ltype = row.text(0);
            lbody = row.text(1);
          });
          !st) {
        return st;
      }
      if (ltype == "StateLink" && lbody.compare(0, prefix.size(), prefix) == 0) {
        if (auto gone = remove_id(l, true); !gone) return gone.error();
      }
    }
  }
  return t.commit();
}

Status Store::store_value(const AtomSpace& space, Handle h, Handle key) {
  if (!space.contains(h)) return Error{"store-value: the atom is not in the atomspace"};
  Transaction t(*this, true);
  if (!t.status()) return t.status();
  auto id = id_of(space, h, true);
  if (!id) return id.error();
  Value v = space.value(h, key);
  if (v.kind == Value::Kind::kNone) {
    auto k = id_of(space, key, false);
    if (!k) return k.error();
    if (Status s = st_->drop_value->run({id.value(), k.value()}); !s) return s;
    return t.commit();
  }
  if (Status s = write_value(space, h, id.value(), key); !s) return s;
  return t.commit();
}

Result<std::size_t> Store::store_atomspace(const AtomSpace& space) {
  Transaction t(*this, true);
  if (!t.status()) return t.status().error();
  std::size_t n = 0;
  for (Handle h : space.atoms()) {
    auto id = id_of(space, h, true);
    if (!id) return id.error();
    // Stored now or before: its truth value and values are the space's.
    if (!space.tv(h).is_default() || !space.keys(h).empty()) {
      if (Status s = write_atom_data(space, h, id.value()); !s) return s.error();
    }
    ++n;
  }
  if (Status s = t.commit(); !s) return s.error();
  return n;
}

Result<std::vector<Handle>> Store::read_atoms(AtomSpace& space, const std::vector<std::int64_t>& wanted, bool all,
                                              std::optional<Type> only) {
  StagedAtoms staged({*st_->get, *st_->all, *st_->values_of, *st_->all_values}, url_);
  if (Status s = all ? staged.stage_all() : staged.stage_wanted(wanted); !s) return s.error();
  if (Status s = staged.check(); !s) return s.error();
  Result<std::vector<Handle>> result = staged.add(space, all ? staged.ids(only) : wanted, !all);
  if (!result) return result;
  if (ids_owner_.lock() != space.shared_table_ptr()) {
    ids_.clear();
    ids_owner_ = space.shared_table_ptr();
  }
  for (const auto& [id, h] : staged.made()) {
    if (!h) continue;
    if (ids_.size() <= h.id) ids_.resize(h.id + 1, 0);
    ids_[h.id] = id;
  }
  return result;
}

Result<bool> Store::fetch_atom(AtomSpace& space, Handle h) {
  Transaction t(*this, false);
  if (!t.status()) return t.status().error();
  auto id = id_of(space, h, false);
  if (!id) return id.error();
  if (id.value() == 0) return false;
  auto r = read_atoms(space, {id.value()}, false, std::nullopt);
  if (!r) return r.error();
  if (Status s = t.commit(); !s) return s.error();
  return true;
}

Result<std::size_t> Store::fetch_incoming_set(AtomSpace& space, Handle h, std::optional<Type> type) {
  Transaction t(*this, false);
  if (!t.status()) return t.status().error();
  auto id = id_of(space, h, false);
  if (!id) return id.error();
  if (id.value() == 0) return std::size_t{0};
  std::vector<std::int64_t> links;
  if (Status s = st_->incoming->run({id.value()}, [&](const Row& r) { links.push_back(r.integer(0)); }); !s) {
    return s.error();
  }
  if (type) {
    std::vector<std::int64_t> kept;
    const std::string tname = TypeRegistry::instance().name(*type);
    for (std::int64_t l : links) {
      bool match = false;
      if (Status s = st_->get->run({l}, [&](const Row& r) { match = r.text(0) == tname; }); !s) return s.error();
      if (match) kept.push_back(l);
    }
    links = std::move(kept);
  }
  auto r = read_atoms(space, links, false, std::nullopt);
  if (!r) return r.error();
  if (Status s = t.commit(); !s) return s.error();
  return links.size();
}

Result<std::size_t> Store::load_atomspace(AtomSpace& space, std::optional<Type> type) {
  Transaction t(*this, false);
  if (!t.status()) return t.status().error();
  // Read and checked as a whole, even when only one type is wanted.
  auto r = read_atoms(space, {}, true, type);
  if (!r) return r.error();
  if (Status s = t.commit(); !s) return s.error();
  return r->size();
}

Result<bool> Store::remove_id(std::int64_t a, bool recursive) {
  std::vector<std::int64_t> links;
  if (Status s = st_->incoming->run({a}, [&](const Row& r) { links.push_back(r.integer(0)); }); !s) return s.error();
  if (!links.empty() && !recursive) return false;
  for (std::int64_t l : links) {
    if (auto r = remove_id(l, true); !r) return r;
  }
  for (auto* st : {st_->drop_values.get(), st_->drop_edges.get(), st_->drop_atom.get()}) {
    if (Status s = st->run({a}); !s) return s.error();
  }
  return true;
}

Result<bool> Store::remove(const AtomSpace& space, Handle h, bool recursive) {
  Transaction t(*this, true);
  if (!t.status()) return t.status().error();
  auto id = id_of(space, h, false);
  if (!id) return id.error();
  if (id.value() == 0) return true;  // not stored: nothing to remove
  auto r = remove_id(id.value(), recursive);
  if (!r || !r.value()) return r;
  forget_ids();
  if (Status s = t.commit(); !s) return s.error();
  return true;
}

Result<std::size_t> Store::size() {
  std::int64_t n = 0;
  if (Status s = st_->count->run({}, [&](const Row& r) { n = r.integer(0); }); !s) return s.error();
  return static_cast<std::size_t>(n);
}

}  // namespace atomplan::persist
