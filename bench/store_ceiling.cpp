// store_ceiling: how fast SQLite alone writes a universe on this machine -- no reading of recipes, no
// canonical keys, no de-duplication, only the rows. The rows of a database that import_bench made
// (x1000 by default) are copied with INSERT ... SELECT into a fresh database in one transaction, the
// way Store's bulk merge writes them: the project's connection settings, indexes built after the
// rows, foreign keys checked once before commit. Two layouts:
//   schema   schema.sql as it is;
//   packed   the fewest rows the same content fits in: one row per label, state, object node, unit
//            and source; ingredients, states, unit sides and occurrences packed as text in their
//            row; only the four key indexes (no reverse edge index, no occurrence table);
//   packed, no journal   the same without WAL or any journal (not crash-safe: for comparison only).
// Each prints its phases and the ceiling it sets on import speed: unit occurrences / seconds of
// writing (the copy's time less the time to read the source rows).
// Usage: store_ceiling [database made by import_bench, default <tmp>/foonkb_import_bench/1000x.db]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/measure.h"
#include "embedded/foonkb/sql.h"
#include "src/model/error.h"
#include "src/store/sqlite.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

std::string quoted(const std::filesystem::path& path) {
  std::string text = "'";
  for (char c : path.string()) text += c == '\'' ? std::string("''") : std::string(1, c);
  return text + "'";
}

std::vector<std::string> texts(sqlite::Database& database, const std::string& sql) {
  std::vector<std::string> result;
  sqlite::Statement(database, sql, "store_ceiling").rows([&](sqlite::Statement& row) { result.push_back(row.text(0)); });
  return result;
}

// The packed layout: the same content as schema.sql's tables, in the fewest rows.
constexpr const char* kPackedTables = R"(
CREATE TABLE object_label (id INTEGER PRIMARY KEY, label TEXT NOT NULL, foon_id INTEGER);
CREATE TABLE state_label (id INTEGER PRIMARY KEY, label TEXT NOT NULL, foon_id INTEGER);
CREATE TABLE motion_label (id INTEGER PRIMARY KEY, label TEXT NOT NULL, foon_id INTEGER);
CREATE TABLE state (id INTEGER PRIMARY KEY, state_label_id INTEGER NOT NULL, related_id INTEGER, key TEXT NOT NULL,
                    ingredients TEXT);
CREATE TABLE object_node (id INTEGER PRIMARY KEY, object_label_id INTEGER NOT NULL, key TEXT NOT NULL, states TEXT);
CREATE TABLE functional_unit (id INTEGER PRIMARY KEY, motion_label_id INTEGER NOT NULL, key TEXT NOT NULL,
                              inputs TEXT, outputs TEXT);
CREATE TABLE source (id INTEGER PRIMARY KEY, kind TEXT NOT NULL, name TEXT NOT NULL, path TEXT NOT NULL,
                     content_hash TEXT NOT NULL, details TEXT NOT NULL, imported_at TEXT NOT NULL, goals TEXT,
                     occurrences TEXT, UNIQUE (kind, content_hash));
)";
const std::vector<std::string> kPackedIndexes = {
    "CREATE UNIQUE INDEX object_label_by_label ON object_label(label)",
    "CREATE UNIQUE INDEX state_by_key ON state(key)",
    "CREATE UNIQUE INDEX object_node_by_key ON object_node(key)",
    "CREATE UNIQUE INDEX functional_unit_by_key ON functional_unit(key)",
};
// From a schema.sql database attached as `original`.
constexpr const char* kPackedFill = R"(
INSERT INTO object_label SELECT * FROM original.object_label;
INSERT INTO state_label SELECT * FROM original.state_label;
INSERT INTO motion_label SELECT * FROM original.motion_label;
INSERT INTO state SELECT s.id, s.state_label_id, s.related_id, s.key,
  (SELECT group_concat(object_label_id) FROM original.state_ingredient i WHERE i.state_id = s.id) FROM original.state s;
INSERT INTO object_node SELECT o.id, o.object_label_id, o.key,
  (SELECT group_concat(state_id) FROM original.object_node_state s WHERE s.object_node_id = o.id) FROM original.object_node o;
INSERT INTO functional_unit SELECT u.id, u.motion_label_id, u.key,
  (SELECT group_concat(in_motion || ':' || object_node_id) FROM original.unit_object x WHERE x.unit_id = u.id AND role = 'input'),
  (SELECT group_concat(in_motion || ':' || object_node_id) FROM original.unit_object x WHERE x.unit_id = u.id AND role = 'output')
  FROM original.functional_unit u;
INSERT INTO source SELECT s.id, s.kind, s.name, s.path, s.content_hash, s.details, s.imported_at,
  (SELECT group_concat(object_node_id || ' ' || category_tag, ';') FROM original.source_goal g WHERE g.source_id = s.id),
  (SELECT group_concat(unit_id || ' ' || line || ' ' || start_raw || ' ' || end_raw || ' ' || ifnull(start_seconds, '') || ' ' ||
                       ifnull(end_seconds, ''), ';') FROM original.occurrence o WHERE o.source_id = s.id ORDER BY o.position)
  FROM original.source s;
)";

// Copies every table of the database attached as `source` into `into` (same layout, no indexes yet)
// in one transaction, then builds `indexes`, checks foreign keys and commits; prints the phases.
// The copy's rows phase includes reading the source, which is timed alone first (reading every row
// of every table, warm) so that it can be told apart.
void timed_copy(const char* layout, sqlite::Database& into, const std::vector<std::string>& indexes, size_t occurrences) {
  const std::vector<std::string> tables =
      texts(into, "SELECT name FROM source.sqlite_schema WHERE type = 'table' ORDER BY rowid");
  auto read_all = [&] {
    for (const std::string& table : tables)
      sqlite::Statement(into, "SELECT * FROM source.\"" + table + "\"", table).rows([](sqlite::Statement&) {});
  };
  read_all();  // warms the file cache
  const auto read_start = Clock::now();
  read_all();
  const double reading = seconds_since(read_start);
  const auto start = Clock::now();
  const double cpu_start = cpu_seconds();
  auto lap = [last = start]() mutable {
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    return seconds;
  };
  into.execute("BEGIN", "begin");
  for (const std::string& table : tables)
    into.execute("INSERT INTO main.\"" + table + "\" SELECT * FROM source.\"" + table + "\"", table);
  const double rows = lap();
  for (const std::string& index : indexes) into.execute(index, "index build");
  const double index_builds = lap();
  sqlite::Statement(into, "PRAGMA main.foreign_key_check", "foreign key check").rows([](sqlite::Statement&) {
    throw Error(ErrorKind::Failed, "foreign key violation in the copied universe");
  });
  const double foreign_keys = lap();
  into.execute("COMMIT", "commit");
  const double commit = lap();
  const double total = seconds_since(start), cpu = cpu_seconds() - cpu_start;
  const double writing = total - reading;  // the ceiling leaves the reading out
  std::printf("%s layout: %zu tables, rows %.2f s (of which reading the source %.2f s), index builds %.2f s, foreign key check %.2f s, commit %.2f s; "
              "total %.2f s wall, %.2f s cpu -> writing alone %.2f s, ceiling %.0f units/s wall for %zu unit occurrences\n",
              layout, tables.size(), rows, reading, index_builds, foreign_keys, commit, total, cpu, writing, occurrences / writing,
              occurrences);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path work = std::filesystem::temp_directory_path() / "foonkb_import_bench";
  std::filesystem::path original = work / "1000x.db";
  CLI::App app("SQLite's own write speed for a universe: the ceiling it sets on import");
  app.add_option("database", original, "a database made by import_bench (default: its x1000 one)");
  CLI11_PARSE(app, argc, argv);
  if (!std::filesystem::is_regular_file(original)) {
    std::fprintf(stderr, "store_ceiling: %s not found: run import_bench (x1000) first, or name a database\n",
                 original.c_str());
    return 1;
  }
  try {
    size_t occurrences = 0;
    {
      auto database = sqlite::Database::open(original);
      occurrences = std::stoul(texts(database, "SELECT count(*) FROM occurrence").at(0));
    }

    {  // schema.sql, with the project's connection settings and its bulk merge's deferred indexes
      auto into = sqlite::Database::open(fresh_database(work, "ceiling_schema"));
      into.execute(sql::connection_setup);
      into.execute(sql::schema);
      const std::vector<std::string> indexes =
          texts(into, "SELECT sql FROM sqlite_schema WHERE type = 'index' AND sql IS NOT NULL");
      into.execute(sql::bulk_indexes_drop);
      into.execute(sql::foreign_keys_off);
      into.execute("ATTACH " + quoted(original) + " AS source", "attach");
      timed_copy("schema", into, indexes, occurrences);
    }

    const std::filesystem::path packed = fresh_database(work, "ceiling_packed_source");
    {  // the packed rows, made once from the original (not timed)
      auto database = sqlite::Database::open(packed);
      database.execute(kPackedTables, "packed tables");
      database.execute("ATTACH " + quoted(original) + " AS original", "attach");
      database.execute(std::string("BEGIN;") + kPackedFill + "COMMIT;", "packed fill");
    }
    // With the project's settings (WAL), then with no journal at all: what crash safety costs.
    for (const bool journal : {true, false}) {
      auto into = sqlite::Database::open(fresh_database(work, journal ? "ceiling_packed" : "ceiling_packed_no_journal"));
      into.execute(sql::connection_setup);
      if (!journal) into.execute("PRAGMA journal_mode = OFF", "journal off");
      into.execute(kPackedTables, "packed tables");
      into.execute("ATTACH " + quoted(packed) + " AS source", "attach");
      timed_copy(journal ? "packed" : "packed, no journal", into, kPackedIndexes, occurrences);
    }
  } catch (const Error& error) {
    std::fprintf(stderr, "store_ceiling: %s\n", error.what());
    return 1;
  }
  std::printf("peak memory: %.1f MiB\n", peak_mebibytes());
  return 0;
}
