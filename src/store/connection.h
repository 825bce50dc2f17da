// The store's view of a database, whichever engine holds it: a Connection runs named statements
// (queries/*.sql, or the engine's variant of one) and a Statement binds parameters and reads rows.
// SQLite (src/store/sqlite.h) and PostgreSQL (src/store/postgresql.h) implement them; the merge
// and the reads (store.cpp, store_read.cpp, universe_read.cpp) are written once against these.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "src/model/embedded_text.h"

namespace foonkb::db {

enum class Dialect { sqlite, postgresql };

class Statement {
 public:
  virtual ~Statement() = default;

  // Resets the statement and clears its bindings, ready for new parameters.
  virtual Statement& start() = 0;
  // Text is bound without a copy where the engine allows it: it must stay alive until the
  // statement has run (run, insert, find_*, rows), as it does in the usual start().bind(...).run().
  virtual Statement& bind(int index, std::string_view value) = 0;
  virtual Statement& bind(int index, int64_t value) = 0;
  virtual Statement& bind(int index, const std::optional<double>& value) = 0;
  virtual Statement& bind_null(int index) = 0;

  // Runs an INSERT or UPDATE (or any statement whose rows are not read) and resets. PostgreSQL
  // sends it without waiting: its failure is thrown by a later call on the same connection, at
  // the latest by Connection::finish_sent (Store::transaction calls it before it ends a
  // transaction or savepoint).
  virtual void run() = 0;
  // Runs an INSERT and returns the new row's id (queries/pg/ variants say RETURNING id); it waits.
  virtual int64_t insert() = 0;
  // The first column of the first row, then resets; nullopt when there is no row.
  std::optional<int64_t> find_integer() {
    Resetter reset{this};
    if (!step()) return std::nullopt;
    return integer(0);
  }
  // Calls `row(*this)` for every result row, then resets (also when `row` throws).
  template <class Row>
  void rows(Row&& row) {
    Resetter reset{this};
    while (step()) row(*this);
  }

  // Columns of the current row. A NULL reads as 0, 0.0 or "".
  virtual int64_t integer(int column) const = 0;
  virtual double real(int column) const = 0;
  virtual bool is_null(int column) const = 0;
  virtual std::string text(int column) const = 0;

 protected:
  virtual bool step() = 0;  // to the next row: false at the end
  virtual void reset() = 0;

 private:
  struct Resetter {
    Statement* statement;
    ~Resetter() { statement->reset(); }
  };
};

class Connection {
 public:
  virtual ~Connection() = default;
  virtual Dialect dialect() const = 0;
  // What error messages name: the file, or the URL without its password.
  virtual const std::string& location() const = 0;
  // Runs one or more statements without results (schema, settings, transaction control).
  virtual void execute(std::string_view sql, std::string_view what) = 0;
  // `query`'s text in this engine's dialect: its queries/pg/ variant on PostgreSQL, when there is one.
  virtual const EmbeddedText& dialect_of(const EmbeddedText& query) const = 0;
  virtual std::unique_ptr<Statement> prepare(const EmbeddedText& query) = 0;
  // Right after a write transaction's BEGIN: waits for the universe's write lock. SQLite's
  // BEGIN IMMEDIATE has taken it already.
  virtual void lock_for_writing() {}
  // Throws the failure of any statement Statement::run sent without waiting for it.
  virtual void finish_sent() {}

  void execute(const EmbeddedText& query) {
    const EmbeddedText& text = dialect_of(query);
    execute(text.text, text.name);
  }
};

}  // namespace foonkb::db
