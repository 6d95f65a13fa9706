// The SQLite driver of sql.h.
#include <sqlite3.h>

#include <charconv>
#include <chrono>
#include <thread>
#include <vector>

#include "persist/sql.h"

namespace atomplan::persist {
namespace {

class SqliteRow final : public Row {
 public:
  explicit SqliteRow(sqlite3_stmt* s) : s_(s) {}
  bool null(int c) const override { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
  std::int64_t integer(int c) const override { return sqlite3_column_int64(s_, c); }
  double real(int c) const override { return sqlite3_column_double(s_, c); }
  std::string_view text(int c) const override {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, c));
    return p == nullptr ? std::string_view{} : std::string_view(p, static_cast<std::size_t>(sqlite3_column_bytes(s_, c)));
  }

 private:
  sqlite3_stmt* s_;
};

Error sqlite_error(sqlite3* db, std::string_view what) {
  int code = sqlite3_extended_errcode(db);
  std::string msg = std::string(what) + ": " + sqlite3_errmsg(db);
  if ((code & 0xff) == SQLITE_BUSY || (code & 0xff) == SQLITE_LOCKED) {
    msg += " (another process held the knowledge base longer than the busy timeout)";
  }
  return Error{msg};
}

class SqliteStatement final : public Statement {
 public:
  SqliteStatement(sqlite3* db, sqlite3_stmt* s) : db_(db), s_(s) {}
  ~SqliteStatement() override { sqlite3_finalize(s_); }
  Status run(std::span<const SqlValue> params, const RowFn& on_row) override {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
    for (std::size_t i = 0; i < params.size(); ++i) {
      int at = static_cast<int>(i) + 1;
      const SqlValue& p = params[i];
      int rc = SQLITE_OK;
      if (const auto* n = std::get_if<std::int64_t>(&p)) {
        rc = sqlite3_bind_int64(s_, at, *n);
      } else if (const auto* d = std::get_if<double>(&p)) {
        rc = sqlite3_bind_double(s_, at, *d);
      } else if (const auto* t = std::get_if<std::string>(&p)) {
        rc = sqlite3_bind_text(s_, at, t->data(), static_cast<int>(t->size()), SQLITE_STATIC);
      } else {
        rc = sqlite3_bind_null(s_, at);
      }
      if (rc != SQLITE_OK) return sqlite_error(db_, "binding a parameter");
    }
    SqliteRow row(s_);
    for (;;) {
      int rc = sqlite3_step(s_);
      if (rc == SQLITE_ROW) {
        if (on_row) on_row(row);
        continue;
      }
      if (rc == SQLITE_DONE) break;
      Error e = sqlite_error(db_, sqlite3_sql(s_));
      sqlite3_reset(s_);
      return e;
    }
    sqlite3_reset(s_);
    return Ok{};
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_;
};

class SqliteDatabase final : public Database {
 public:
  explicit SqliteDatabase(sqlite3* db) : db_(db) {}
  ~SqliteDatabase() override { sqlite3_close_v2(db_); }
  Backend backend() const override { return Backend::kSQLite; }
  Status exec(std::string_view sql) override {
    std::string s(sql);
    char* err = nullptr;
    if (sqlite3_exec(db_, s.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      Error e = sqlite_error(db_, s.substr(0, s.find_first_of("(\n")));
      sqlite3_free(err);
      return e;
    }
    return Ok{};
  }
  Result<std::unique_ptr<Statement>> prepare(std::string_view sql) override {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &s, nullptr) !=
        SQLITE_OK) {
      return sqlite_error(db_, "preparing " + std::string(sql));
    }
    return std::unique_ptr<Statement>(std::make_unique<SqliteStatement>(db_, s));
  }
  Status begin(bool write) override { return exec(write ? "BEGIN IMMEDIATE" : "BEGIN"); }
  Status commit() override { return exec("COMMIT"); }
  void rollback() override {
    if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }

 private:
  sqlite3* db_;
};

}  // namespace

Result<std::unique_ptr<Database>> open_sqlite(const std::string& path, int busy_ms, bool sync_full) {
  sqlite3* db = nullptr;
  int rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string msg = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    return Error{"cannot open the knowledge base " + path + ": " + msg};
  }
  auto d = std::make_unique<SqliteDatabase>(db);
  sqlite3_busy_timeout(db, busy_ms);
  // 16 MB of page cache: a whole-space store does not spill to the file mid-transaction.
  std::string pragmas = "PRAGMA journal_mode=WAL; PRAGMA cache_size=-16384; PRAGMA synchronous=";
  pragmas += sync_full ? "FULL" : "NORMAL";
  // Switching a new file to WAL takes its lock; SQLite may answer "locked" at
  // once, without its busy handler, while another connection creates the
  // same file (it would deadlock): retried here within the busy timeout.
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(busy_ms);
  for (;;) {
    Status s = d->exec(pragmas);
    if (s) break;
    const int code = sqlite3_errcode(db);
    if ((code != SQLITE_BUSY && code != SQLITE_LOCKED) || std::chrono::steady_clock::now() >= until) {
      return Error{"cannot open the knowledge base " + path + ": " + s.error().message};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::unique_ptr<Database>(std::move(d));
}

}  // namespace atomplan::persist
