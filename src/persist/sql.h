// A small SQL interface with two drivers, SQLite (the embedded default: one
// file, nothing to start) and PostgreSQL (one database that several robots
// share). The store (store.h) and the lessons (lessons.h) speak the SQL both
// understand; only the schema and a few upserts differ per backend.
//
// Parameters are written $1, $2, ... and used in order (SQLite numbers `$N`
// names by first appearance, so they must appear in order). A Database is one
// connection: use it from one thread at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "atomplan/result.h"

namespace atomplan::persist {

enum class Backend { kSQLite, kPostgres };

// A parameter: null, an integer, a real or a text.
using SqlValue = std::variant<std::monostate, std::int64_t, double, std::string>;

// One row of a result, valid during the callback.
class Row {
 public:
  virtual ~Row() = default;
  virtual bool null(int column) const = 0;
  virtual std::int64_t integer(int column) const = 0;
  virtual double real(int column) const = 0;
  virtual std::string_view text(int column) const = 0;
};
using RowFn = std::function<void(const Row&)>;

class Statement {
 public:
  virtual ~Statement() = default;
  // Runs the statement with `params`, calling `on_row` for each row.
  virtual Status run(std::span<const SqlValue> params, const RowFn& on_row = nullptr) = 0;
  Status run(std::initializer_list<SqlValue> params, const RowFn& on_row = nullptr) {
    return run(std::span<const SqlValue>(params.begin(), params.size()), on_row);
  }
};

class Database {
 public:
  virtual ~Database() = default;
  virtual Backend backend() const = 0;
  // Runs statements that return nothing (several, separated by ';').
  virtual Status exec(std::string_view sql) = 0;
  virtual Result<std::unique_ptr<Statement>> prepare(std::string_view sql) = 0;
  // A transaction; `write` takes the database's write lock for its whole
  // length (SQLite: BEGIN IMMEDIATE; PostgreSQL: a transaction-scoped
  // advisory lock), so that a check and the write it allows are one step
  // even between processes.
  virtual Status begin(bool write) = 0;
  virtual Status commit() = 0;
  virtual void rollback() = 0;
};

// Opens `path` (created if absent) in WAL mode: readers do not block the
// writer, and a second writer waits up to `busy_ms` for the first one.
// `sync_full`: every commit reaches the disk (power-loss safe); otherwise a
// commit survives the process being killed, not the machine losing power.
Result<std::unique_ptr<Database>> open_sqlite(const std::string& path, int busy_ms, bool sync_full);
// Connects with a libpq connection string or URI (postgresql://...).
Result<std::unique_ptr<Database>> open_postgres(const std::string& conninfo);

}  // namespace atomplan::persist
