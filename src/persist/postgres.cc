// The PostgreSQL driver of sql.h, over libpq (loaded at the first connection).
#include <dlfcn.h>
#include <libpq-fe.h>

#include <charconv>
#include <mutex>
#include <string>
#include <type_traits>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "persist/sql.h"

namespace atomplan::persist {
namespace {

// libpq, loaded when a PostgreSQL knowledge base is first opened: linked,
// it would bring a dozen libraries (Kerberos, LDAP, TLS) into every start
// of the program, most of whose runs never open one.
struct Libpq {
  decltype(&::PQclear) clear = nullptr;
  decltype(&::PQconnectdb) connectdb = nullptr;
  decltype(&::PQerrorMessage) errorMessage = nullptr;
  decltype(&::PQexecPrepared) execPrepared = nullptr;
  decltype(&::PQexec) exec = nullptr;
  decltype(&::PQfinish) finish = nullptr;
  decltype(&::PQgetisnull) getisnull = nullptr;
  decltype(&::PQgetlength) getlength = nullptr;
  decltype(&::PQgetvalue) getvalue = nullptr;
  decltype(&::PQntuples) ntuples = nullptr;
  decltype(&::PQprepare) prepare = nullptr;
  decltype(&::PQresultErrorMessage) resultErrorMessage = nullptr;
  decltype(&::PQresultStatus) resultStatus = nullptr;
  decltype(&::PQsetNoticeProcessor) setNoticeProcessor = nullptr;
  decltype(&::PQstatus) status = nullptr;
  decltype(&::PQtransactionStatus) transactionStatus = nullptr;
};
const Libpq* pq = nullptr;

// Loads libpq once; the reason it could not be, else empty.
std::string load_libpq() {
  static std::once_flag once;
  static std::string why;
  std::call_once(once, [] {
    void* h = dlopen("libpq.so.5", RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) {
      const char* e = dlerror();
      why = std::string("libpq.so.5 is not installed (") + (e != nullptr ? e : "?") + ")";
      return;
    }
    static Libpq l;
    bool ok = true;
    auto load = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(h, name));
      if (fn == nullptr) why = std::string("libpq.so.5 has no ") + name;
      return fn != nullptr;
    };
    ok = ok && load(l.clear, "PQclear");
    ok = ok && load(l.connectdb, "PQconnectdb");
    ok = ok && load(l.errorMessage, "PQerrorMessage");
    ok = ok && load(l.execPrepared, "PQexecPrepared");
    ok = ok && load(l.exec, "PQexec");
    ok = ok && load(l.finish, "PQfinish");
    ok = ok && load(l.getisnull, "PQgetisnull");
    ok = ok && load(l.getlength, "PQgetlength");
    ok = ok && load(l.getvalue, "PQgetvalue");
    ok = ok && load(l.ntuples, "PQntuples");
    ok = ok && load(l.prepare, "PQprepare");
    ok = ok && load(l.resultErrorMessage, "PQresultErrorMessage");
    ok = ok && load(l.resultStatus, "PQresultStatus");
    ok = ok && load(l.setNoticeProcessor, "PQsetNoticeProcessor");
    ok = ok && load(l.status, "PQstatus");
    ok = ok && load(l.transactionStatus, "PQtransactionStatus");
    if (ok) pq = &l;
  });
  return why;
}

std::string trimmed(const char* msg) {
  std::string s = msg == nullptr ? "" : msg;
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class PgRow final : public Row {
 public:
  PgRow(const PGresult* r, int row) : r_(r), row_(row) {}
  bool null(int c) const override { return pq->getisnull(r_, row_, c) != 0; }
  std::int64_t integer(int c) const override {
    std::string_view t = text(c);
    std::int64_t v = 0;
    std::from_chars(t.data(), t.data() + t.size(), v);
    return v;
  }
  double real(int c) const override { return std::strtod(pq->getvalue(r_, row_, c), nullptr); }
  std::string_view text(int c) const override {
    return {pq->getvalue(r_, row_, c), static_cast<std::size_t>(pq->getlength(r_, row_, c))};
  }

 private:
  const PGresult* r_;
  int row_;
};

struct ResultGuard {
  PGresult* r;
  ~ResultGuard() { pq->clear(r); }
};

Status check(PGconn* c, PGresult* r, std::string_view what) {
  ExecStatusType st = pq->resultStatus(r);
  if (st == PGRES_COMMAND_OK || st == PGRES_TUPLES_OK) return Ok{};
  std::string msg = trimmed(pq->resultErrorMessage(r));
  if (msg.empty()) msg = trimmed(pq->errorMessage(c));
  return Error{std::string(what) + ": " + msg};
}

class PgStatement final : public Statement {
 public:
  PgStatement(PGconn* c, std::string name, std::string sql) : c_(c), name_(std::move(name)), sql_(std::move(sql)) {}
  // The server keeps a prepared statement until the connection ends.
  ~PgStatement() override { pq->clear(pq->exec(c_, ("DEALLOCATE " + name_).c_str())); }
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
    ResultGuard g{pq->execPrepared(c_, name_.c_str(), static_cast<int>(params.size()), values.data(), nullptr, nullptr, 0)};
    if (Status s = check(c_, g.r, sql_.substr(0, 60)); !s) return s;
    if (on_row) {
      for (int i = 0, n = pq->ntuples(g.r); i < n; ++i) on_row(PgRow(g.r, i));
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
  ~PgDatabase() override { pq->finish(c_); }
  Backend backend() const override { return Backend::kPostgres; }
  Status exec(std::string_view sql) override {
    std::string s(sql);
    ResultGuard g{pq->exec(c_, s.c_str())};
    return check(c_, g.r, s.substr(0, 60));
  }
  Result<std::unique_ptr<Statement>> prepare(std::string_view sql) override {
    std::string name = "atomplan_" + std::to_string(++statements_);
    std::string s(sql);
    ResultGuard g{pq->prepare(c_, name.c_str(), s.c_str(), 0, nullptr)};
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
    if (pq->transactionStatus(c_) != PQTRANS_IDLE) pq->clear(pq->exec(c_, "ROLLBACK"));
  }

 private:
  PGconn* c_;
  int statements_ = 0;
};

}  // namespace

Result<std::unique_ptr<Database>> open_postgres(const std::string& conninfo) {
  if (std::string why = load_libpq(); !why.empty()) return Error{"cannot open the knowledge base " + conninfo + ": " + why};
  PGconn* c = pq->connectdb(conninfo.c_str());
  if (c == nullptr || pq->status(c) != CONNECTION_OK) {
    std::string msg = c != nullptr ? trimmed(pq->errorMessage(c)) : "out of memory";
    pq->finish(c);
    return Error{"cannot connect to the knowledge base " + conninfo + ": " + msg};
  }
  auto d = std::make_unique<PgDatabase>(c);
  // Notices (e.g. "relation already exists, skipping") are not the user's business.
  pq->setNoticeProcessor(c, [](void*, const char*) {}, nullptr);
  if (Status s = d->exec("SET client_min_messages = warning"); !s) return s.error();
  return std::unique_ptr<Database>(std::move(d));
}

}  // namespace atomplan::persist
