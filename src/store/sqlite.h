// RAII handles for SQLite: a Database owns one connection, a Statement one prepared statement
// (the SQLite side of src/store/connection.h). Failures throw foonkb::Error (Failed; BadInput when
// the file is not a database). A Statement is reset after every use (run, find_*, rows), so no read
// stays open behind the caller's back.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "src/model/embedded_text.h"
#include "src/store/busy_wait.h"
#include "src/store/connection.h"

namespace foonkb::sqlite {

class Database : public db::Connection {
 public:
  static Database open(const std::filesystem::path& path);

  // Replaces SQLite's busy timeout with `wait`; a lock held longer fails with Error(Failed) saying so.
  void wait_when_busy(BusyWait wait);

  sqlite3* handle() const { return handle_.get(); }
  const std::filesystem::path& path() const { return path_; }
  db::Dialect dialect() const override { return db::Dialect::sqlite; }
  const std::string& location() const override { return location_; }
  // Runs one or more statements without results (schema, pragmas, transaction control).
  void execute(std::string_view sql, std::string_view what) override;
  using db::Connection::execute;  // one of queries/*.sql
  const EmbeddedText& dialect_of(const EmbeddedText& query) const override { return query; }
  std::unique_ptr<db::Statement> prepare(const EmbeddedText& query) override;
  int64_t last_insert_id() const { return sqlite3_last_insert_rowid(handle()); }
  bool in_transaction() const { return sqlite3_get_autocommit(handle()) == 0; }
  // Throws the error of the last failed call, `what` naming the statement.
  [[noreturn]] void fail(int code, std::string_view what) const;

 private:
  struct Closer {
    void operator()(sqlite3* handle) const { sqlite3_close_v2(handle); }
  };
  struct Waiting;  // the busy handler's state, at a stable address
  std::shared_ptr<Waiting> waiting_;  // declared before handle_: the connection closes first
  std::unique_ptr<sqlite3, Closer> handle_;
  std::filesystem::path path_;
  std::string location_;
};

class Statement : public db::Statement {
 public:
  Statement(Database& database, std::string_view sql, std::string name);

  // Text is bound without a copy (merge binds millions of keys).
  Statement& start() override;
  Statement& bind(int index, std::string_view value) override;
  Statement& bind(int index, int64_t value) override;
  Statement& bind(int index, const std::optional<double>& value) override;
  Statement& bind_null(int index) override;

  void run() override;
  int64_t insert() override;
  // db::Statement::rows, with the row as this SQLite statement.
  template <class Row>
  void rows(Row&& row) {
    Resetter reset{this};
    while (step()) row(*this);
  }

  int64_t integer(int column) const override { return sqlite3_column_int64(handle_.get(), column); }
  double real(int column) const override { return sqlite3_column_double(handle_.get(), column); }
  bool is_null(int column) const override { return sqlite3_column_type(handle_.get(), column) == SQLITE_NULL; }
  std::string text(int column) const override;

 protected:
  bool step() override;
  void reset() override { sqlite3_reset(handle_.get()); }

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
  };
  struct Resetter {
    Statement* statement;
    ~Resetter() { sqlite3_reset(statement->handle_.get()); }
  };
  void check_bind(int code);

  Database* database_;
  std::unique_ptr<sqlite3_stmt, Finalizer> handle_;
  std::string name_;
};

}  // namespace foonkb::sqlite
