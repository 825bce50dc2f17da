// RAII handles for PostgreSQL through libpq (loaded on first use, src/store/libpq.h), the
// PostgreSQL side of src/store/connection.h: a Database owns one PGconn, a Statement one
// server-side prepared statement and its last PGresult.
// Statements are the queries/*.sql files, their queries/pg/ variant where the dialect differs;
// SQLite's ?N parameters are sent as PostgreSQL's $N. Values travel as text, results are read
// whole (a universe load is a scan of each table, not a cursor). A statement that returns nothing
// (Statement::run) is sent without waiting for its outcome (libpq's pipeline mode): a merge is
// thousands of small inserts, and a round trip each would be most of its time. The outcomes of
// the statements sent so far are read before the connection's next call that needs an answer
// (finish_sent). Failures throw foonkb::Error (Failed; NotFound when the server cannot be reached).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "src/model/embedded_text.h"
#include "src/store/busy_wait.h"
#include "src/store/connection.h"
#include "src/store/libpq.h"

namespace foonkb::pg {

// Whether `location` names a PostgreSQL database (postgresql://... or postgres://...).
bool is_url(std::string_view location);

// `url` without its password, for messages.
std::string without_password(std::string_view url);

// `sql` with SQLite's ?N (and bare ?) parameters as $N, string literals and comments untouched;
// `count` is set to the highest parameter number.
std::string with_numbered_parameters(std::string_view sql, int& count);

class Database : public db::Connection {
 public:
  static std::unique_ptr<Database> open(const std::string& url);

  // Waits up to wait.limit for another process's write transaction (lock_timeout), telling
  // wait.notice once when the wait begins.
  void wait_when_busy(BusyWait wait);

  db::Dialect dialect() const override { return db::Dialect::postgresql; }
  const std::string& location() const override { return location_; }
  void execute(std::string_view sql, std::string_view what) override;
  using db::Connection::execute;
  const EmbeddedText& dialect_of(const EmbeddedText& query) const override;
  std::unique_ptr<db::Statement> prepare(const EmbeddedText& query) override;
  // Writers take one transaction-scoped advisory lock (queries/pg/universe_lock*.sql): merges run
  // one after another, exactly as if their imports had been run in turn.
  void lock_for_writing() override;

  // Reads the outcome of every statement sent without waiting; throws the first failure.
  void finish_sent() override;
  // Sends prepared statement `name` with `values` without waiting for its outcome.
  void send_without_waiting(const std::string& name, const std::vector<const char*>& values);
  // A lasting copy of a statement's name, for reporting a failure after the statement is gone.
  const std::string& lasting_name(std::string_view name) { return *names_.emplace(name).first; }

  PGconn* handle() const { return handle_.get(); }
  // Throws the error of `result` (or of the connection when there is none), `what` naming the statement.
  [[noreturn]] void fail(const PGresult* result, std::string_view what) const;

 private:
  // The first value of a parameterless query (run unprepared).
  std::string query(const EmbeddedText& statement);

  struct Closer {
    void operator()(PGconn* connection) const { libpq().PQfinish(connection); }
  };
  std::unique_ptr<PGconn, Closer> handle_;
  std::string location_;
  BusyWait wait_;
  std::set<std::string, std::less<>> names_;  // lasting_name's copies
  std::vector<const std::string*> sent_;      // the statements sent without waiting, in order
};

struct ResultClearer {
  void operator()(PGresult* result) const { libpq().PQclear(result); }
};
using Result = std::unique_ptr<PGresult, ResultClearer>;

class Statement : public db::Statement {
 public:
  Statement(Database& database, const EmbeddedText& query);

  Statement& start() override;
  Statement& bind(int index, std::string_view value) override;
  Statement& bind(int index, int64_t value) override;
  Statement& bind(int index, const std::optional<double>& value) override;
  Statement& bind_null(int index) override;

  void run() override;
  int64_t insert() override;

  int64_t integer(int column) const override;
  double real(int column) const override;
  bool is_null(int column) const override { return libpq().PQgetisnull(result_.get(), row_, column) != 0; }
  std::string text(int column) const override;

 protected:
  bool step() override;
  void reset() override;

 private:
  void send();
  std::vector<const char*> values() const;  // the parameters as libpq takes them
  std::string_view cell(int column) const;

  Database* database_;
  const std::string& name_;  // Database::lasting_name
  std::vector<std::optional<std::string>> parameters_;  // by index - 1; nullopt: NULL
  Result result_;
  int row_ = -1;
};

}  // namespace foonkb::pg
