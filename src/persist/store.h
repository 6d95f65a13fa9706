// Store: atoms kept in a database, as OpenCog's StorageNodes keep them.
//
// An atom is stored once by content (type and name, or type and the stored
// atoms it holds), with its truth value and the values on it; a link's
// members are stored before it. Incoming sets can be fetched. The in-memory
// AtomSpace stays the working copy: what is stored or fetched is what the
// caller asks for (store_atom, fetch_atom, load_atomspace, ...), as in OpenCog.
//
// URLs: `sqlite:///abs/path.db` or `sqlite://relative.db` (SQLite, WAL mode,
// created if absent; `?sync=full` for commits that survive power loss), and
// `postgresql://...` / `postgres://...` (a libpq URI; the database must exist).
//
// A store carries its format and version; a store of another version or with
// bad content is refused as a whole, never read half. Every call is one
// transaction unless the caller holds one (Transaction below): a write
// transaction holds the store's write lock, so that one process's check and
// write are one step for every other process on the same store.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atomspace/atomspace.h"
#include "persist/sql.h"
#include "atomplan/result.h"

namespace atomplan::persist {

inline constexpr int kStoreVersion = 1;

struct StoreOptions {
  int busy_ms = 10000;  // SQLite: how long a writer waits for another one
};

class Store {
 public:
  // Opens (and on first use initialises) the store at `url`.
  static Result<std::unique_ptr<Store>> open(const std::string& url, StoreOptions options = {});
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const std::string& url() const { return url_; }
  Database& database() { return *db_; }

  // Stores `h` (with the atoms it holds), its truth value and its values.
  Status store_atom(const atomspace::AtomSpace& space, atomspace::Handle h);
  // Stores one value of `h` (and `h` if needed); a kNone value is removed.
  Status store_value(const atomspace::AtomSpace& space, atomspace::Handle h, atomspace::Handle key);
  // Every atom of `space`; returns how many.
  Result<std::size_t> store_atomspace(const atomspace::AtomSpace& space);

  // Replaces the truth value and values of `h` with the stored ones; false
  // when `h` is not stored.
  Result<bool> fetch_atom(atomspace::AtomSpace& space, atomspace::Handle h);
  // Adds the stored links that hold `h` (of type `type` only, if given),
  // with their values; returns how many.
  Result<std::size_t> fetch_incoming_set(atomspace::AtomSpace& space, atomspace::Handle h,
                                         std::optional<atomspace::Type> type = std::nullopt);
  // Adds every stored atom (of type `type` only, with what it holds, if
  // given) with its values; returns how many were read.
  Result<std::size_t> load_atomspace(atomspace::AtomSpace& space,
                                     std::optional<atomspace::Type> type = std::nullopt);
  // Removes `h` from the store (with the links that hold it when
  // `recursive`); false, and nothing removed, when a stored link holds it
  // and not `recursive`. An atom that is not stored is removed at once.
  Result<bool> remove(const atomspace::AtomSpace& space, atomspace::Handle h, bool recursive);
  // How many atoms the store holds.
  Result<std::size_t> size();

  // A unit of work: every call made while it is alive is one transaction,
  // committed by commit() (rolled back if it is destroyed first). Nested
  // transactions join the outer one.
  class Transaction {
   public:
    Transaction(Store& store, bool write);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    const Status& status() const { return status_; }
    Status commit();

   private:
    Store& store_;
    bool outer_ = false;
    bool done_ = false;
    Status status_ = Ok{};
  };

 private:
  struct Statements;
  Store(std::string url, std::unique_ptr<Database> db);
  Status init_schema();
  // The stored id of `h`, storing it (and its members) when `create`; 0 when
  // absent. Valid within one transaction.
  Result<std::int64_t> id_of(const atomspace::AtomSpace& space, atomspace::Handle h, bool create);
  // The value at `key` of `h` (stored as `id`); all of them.
  Status write_value(const atomspace::AtomSpace& space, atomspace::Handle h, std::int64_t id, atomspace::Handle key);
  Status write_values(const atomspace::AtomSpace& space, atomspace::Handle h, std::int64_t id);
  // The truth value and values of `h` replace the stored ones.
  Status write_atom_data(const atomspace::AtomSpace& space, atomspace::Handle h, std::int64_t id);
  Result<bool> remove_id(std::int64_t id, bool recursive);
  // Reads the atoms with the given ids (and what they hold), validated as a
  // whole before anything is added to `space`; then their values.
  // With `all`, every stored atom is read and those of type `only` (all, if
  // unset) are added, with what they hold.
  Result<std::vector<atomspace::Handle>> read_atoms(atomspace::AtomSpace& space, const std::vector<std::int64_t>& ids,
                                                   bool all, std::optional<atomspace::Type> only);
  void forget_ids();

  std::string url_;
  std::unique_ptr<Database> db_;
  std::unique_ptr<Statements> st_;
  int depth_ = 0;  // open Transactions
  std::weak_ptr<atomspace::AtomTable> ids_owner_;  // the table ids_ is for
  std::vector<std::int64_t> ids_;                 // by handle id; 0 unknown
};

}  // namespace atomplan::persist
