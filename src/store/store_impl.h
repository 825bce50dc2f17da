// Store::Impl: the connection (SQLite or PostgreSQL), its cached prepared statements and the
// key->id caches that make merging fast. Private to src/store (store.cpp writes, store_read.cpp reads).
#pragma once

#include <map>
#include <memory>
#include <unordered_set>
#include <string>
#include <string_view>
#include <vector>

#include "embedded/foonkb/sql.h"
#include "src/store/connection.h"
#include "src/store/key_ids.h"
#include "src/store/store.h"

namespace foonkb {

struct Store::Impl {
  explicit Impl(std::unique_ptr<db::Connection> opened) : database(std::move(opened)) {}

  // The prepared statement of one of queries/*.sql (foonkb::sql::<name>), in the connection's
  // dialect, prepared once per Store.
  db::Statement& statement(const EmbeddedText& query) {
    auto found = statements.find(query.name);
    if (found == statements.end()) found = statements.emplace(query.name, database->prepare(query)).first;
    return *found->second;
  }
  void execute(const EmbeddedText& query) { database->execute(query); }
  bool postgresql() const { return database->dialect() == db::Dialect::postgresql; }

  // Runs `read` on one consistent snapshot (a read transaction unless a write one is open).
  template <class Read>
  auto read_snapshot(Read&& read) {
    if (depth > 0) return read();
    execute(sql::read_begin);
    struct End {
      Impl* impl;
      ~End() {
        try {
          impl->execute(sql::transaction_commit);
        } catch (...) {  // a read-only transaction has nothing to lose
        }
      }
    } end{this};
    return read();
  }

  // A table whose rows the merge numbers itself: ids are given under the write lock, the highest
  // id read when the transaction began plus one per new row, so that inserts need no answer from
  // the database (PostgreSQL sends them without waiting).
  struct KeyTable {
    KeyIds ids;              // canonical key (a label, for the vocabularies) -> row id
    int64_t highest_id = 0;  // in the database, this transaction's new rows included
    int64_t next_id() { return ++highest_id; }
  };
  void drop_caches() {
    for (KeyTable* table : {&object_labels, &state_labels, &motion_labels, &states, &objects, &units}) table->ids.clear();
    for (auto* known : {&object_labels_with_foon_id, &state_labels_with_foon_id, &motion_labels_with_foon_id}) known->clear();
    caches_complete = false;
  }

  std::unique_ptr<db::Connection> database;  // declared first: destroyed after the statements
  std::map<std::string_view, std::unique_ptr<db::Statement>> statements;  // by query name
  KeyTable object_labels, state_labels, motion_labels, states, objects, units;
  // Label rows whose dataset id is known to be set: a label first met without one (an ingredient,
  // a related object, a robot-level value) gets it from the first source that gives it.
  std::unordered_set<int64_t> object_labels_with_foon_id, state_labels_with_foon_id, motion_labels_with_foon_id;
  bool caches_complete = false;  // the caches hold every row: a miss means "not in the database"
  size_t lookups = 0;            // database lookups of keys the caches missed (PostgreSQL: round trips)
  // CREATE statements of the indexes dropped for a bulk merge into an empty database (store.cpp):
  // built again before the transaction commits, or at once when the caches stop being complete.
  std::vector<std::string> deferred_indexes;
  // This transaction is a bulk merge with PRAGMA foreign_keys off: check_foreign_keys before commit.
  bool foreign_keys_deferred = false;
  int64_t data_version = -1;     // queries/data_version.sql when the caches were last known valid
  int depth = 0;                 // transaction nesting: 0 none, 1 transaction, >1 savepoints
};

// Before a SQLite write transaction commits: the universe snapshot rewritten from the tables, or
// removed when the universe is too large to keep one (universe_read.cpp).
void refresh_universe_snapshot(Store::Impl& impl);

}  // namespace foonkb
