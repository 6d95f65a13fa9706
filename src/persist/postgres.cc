// The PostgreSQL driver of sql.h, over libpq.
#include <libpq-fe.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "persist/sql.h"

namespace atomplan::persist {
namespace {

std::string trimmed(const char* msg) {
  std::string s = msg == nullptr ? "" : msg;
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class PgRow final : public Row {
 public:
  PgRow(const PGresult* r, int row) : r_(r), row_(row) {}
  bool null(int c) const override { return PQgetisnull(r_, row_, c) != 0; }
  std::int64_t integer(int c) const override {
    std::string_view t = text(c);
    std::int64_t v = 0;
    std::from_chars(t.data(), t.data() + t.size(), v);
    return v;
  }
  double real(int c) const override { return std::strtod(PQgetvalue(r_, row_, c), nullptr); }
  std::string_view text(int c) const override {
    return {PQgetvalue(r_, row_, c), static_cast<std::size_t>(PQgetlength(r_, row_, c))};
  }

 private:
  const PGresult* r_;
  int row_;
};

struct ResultGuard {
  PGresult* r;
  ~ResultGuard() { PQclear(r); }
};

Status check(PGconn* c, PGresult* r, std::string_view what) {
  ExecStatusType st = PQresultStatus(r);
  if (st == PGRES_COMMAND_OK || st == PGRES_TUPLES_OK) return Ok{};
  std::string msg = trimmed(PQresultErrorMessage(r));
  if (msg.empty()) msg = trimmed(PQerrorMessage(c));
  return Error{std::string(what) + ": " + msg};
}

class PgStatement final : public Statement {
 public:
  PgStatement(PGconn* c, std::string name, std::string sql) : c_(c), name_(std::move(name)), sql_(std::move(sql)) {}
  // The server keeps a prepared statement until the connection ends.
  ~PgStatement() override { PQclear(PQexec(c_, ("DEALLOCATE " + name_).c_str())); }
  Status run(std::span<const SqlValue> params, const RowFn& on_row) override {
    std::vector<std::string> text(params.size());
    std::vector<const char*> values(params.size(), nullptr);
    for (std::size_t i = 0; i < params.size(); ++i) {
      const SqlValue& p = params[i];
      if (const auto* n = std::get_if<std::int64_t>(&p)) {
        text[i] = std::to_string(*n);
      } else if (const auto* d = std::get_if<double>(&p)) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", *d);
        text[i] = buf;
      } else if (const auto* t = std::get_if<std::string>(&p)) {
        text[i] = *t;
      } else {
        continue;
      }
      values[i] = text[i].c_str();
    }
    ResultGuard g{PQexecPrepared(c_, name_.c_str(), static_cast<int>(params.size()), values.data(), nullptr, nullptr, 0)};
    if (Status s = check(c_, g.r, sql_.substr(0, 60)); !s) return s;
    if (on_row) {
      for (int i = 0, n = PQntuples(g.r); i < n; ++i) on_row(PgRow(g.r, i));
    }
    return Ok{};
  }

 private:
  PGconn* c_;
  std::string name_, sql_;
};

class PgDatabase final : public Database {
 public:
  explicit PgDatabase(PGconn* c) : c_(c) {}
  ~PgDatabase() override { PQfinish(c_); }
  Backend backend() const override { return Backend::kPostgres; }
  Status exec(std::string_view sql) override {
    std::string s(sql);
    ResultGuard g{PQexec(c_, s.c_str())};
    return check(c_, g.r, s.substr(0, 60));
  }
  Result<std::unique_ptr<Statement>> prepare(std::string_view sql) override {
    std::string name = "atomplan_" + std::to_string(++statements_);
    std::string s(sql);
    ResultGuard g{PQprepare(c_, name.c_str(), s.c_str(), 0, nullptr)};
    if (Status st = check(c_, g.r, "preparing " + s.substr(0, 60)); !st) return st.error();
    return std::unique_ptr<Statement>(std::make_unique<PgStatement>(c_, std::move(name), std::move(s)));
  }
  Status begin(bool write) override {
    // One writer at a time across every process of the fleet: the lock is
    // released by COMMIT or ROLLBACK.
    return exec(write ? "BEGIN; SELECT pg_advisory_xact_lock(4915274)" : "BEGIN ISOLATION LEVEL REPEATABLE READ");
  }
  Status commit() override { return exec("COMMIT"); }
  void rollback() override {
    if (PQtransactionStatus(c_) != PQTRANS_IDLE) PQclear(PQexec(c_, "ROLLBACK"));
  }

 private:
  PGconn* c_;
  int statements_ = 0;
};

}  // namespace

Result<std::unique_ptr<Database>> open_postgres(const std::string& conninfo) {
  PGconn* c = PQconnectdb(conninfo.c_str());
  if (c == nullptr || PQstatus(c) != CONNECTION_OK) {
    std::string msg = c != nullptr ? trimmed(PQerrorMessage(c)) : "out of memory";
    PQfinish(c);
    return Error{"cannot connect to the knowledge base " + conninfo + ": " + msg};
  }
  auto d = std::make_unique<PgDatabase>(c);
  // Notices (e.g. "relation already exists, skipping") are not the user's business.
  PQsetNoticeProcessor(c, [](void*, const char*) {}, nullptr);
  if (Status s = d->exec("SET client_min_messages = warning"); !s) return s.error();
  return std::unique_ptr<Database>(std::move(d));
}

}  // namespace atomplan::persist
