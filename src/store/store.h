// Store: the persistent FOON universe in one SQLite file, or in a PostgreSQL database that many
// processes share (schema.sql, queries/*.sql, queries/pg/ where PostgreSQL's dialect differs;
// docs/store.md). Every write runs inside transaction(): a command that fails leaves the database
// as it was. A database whose schema version differs from schema.sql's is refused (ErrorKind::BadInput).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "src/model/foon.h"
#include "src/model/universe.h"
#include "src/store/busy_wait.h"

namespace foonkb {

struct MergeReport {
  bool source_was_known = false;  // same kind and content hash: nothing was added
  int64_t source_id = 0;
  size_t units_seen = 0;    // occurrences in the recipe
  size_t units_new = 0;     // units the universe did not have
  size_t objects_new = 0;   // object nodes the universe did not have
};

struct LabelCount {
  std::string label;
  size_t count = 0;
};

struct StoreStats {
  size_t recipes = 0, units = 0, occurrences = 0, object_nodes = 0, objects = 0, states = 0, motions = 0;
  std::vector<LabelCount> top_objects;  // object labels by number of units using them
  std::vector<LabelCount> top_motions;  // motion labels by number of units
};

struct RecipeSummary {
  int64_t id = 0;
  std::string kind, name, path;
  size_t units = 0;
  std::vector<std::string> goals;  // goal object keys, in key order
  std::vector<ObjectNode> goal_nodes;  // the goal object nodes (canonical), in row id order
};

struct SourceRecord {
  int64_t id = 0;
  Source source;            // details included
  std::string imported_at;  // ISO 8601, UTC
};

struct StoredUnit {
  int64_t id = 0;
  FunctionalUnit unit;                      // canonical
  std::vector<int64_t> input_ids, output_ids;  // object node ids, parallel to unit.inputs/outputs
  std::vector<std::pair<std::string, UnitSpan>> occurrences;  // source name and span
};

struct StoredObject {
  int64_t id = 0;
  ObjectNode node;                        // canonical
  std::vector<int64_t> made_by, used_by;  // ids of the units that output / input it
};

struct SearchHit {
  std::string kind;  // "object", "motion", "state", "recipe"
  int64_t id = 0;
  std::string text;
  size_t units = 0;  // units that use it
};

class Store {
 public:
  // Opens (creating when missing) the database at `path`: a SQLite file, or a PostgreSQL URL
  // (postgresql://...; the database must exist, its tables are created when it has none). A
  // database that is not a foonkb database of this version is refused (BadInput) before anything
  // in it changes; a server that cannot be reached is NotFound.
  static Store open(const std::filesystem::path& path);
  // Whether `location` names a PostgreSQL database (postgresql://..., postgres://...), not a file.
  static bool is_server_url(std::string_view location);
  // Whether there is a database to open at `location`: the file exists, or it is a server's URL
  // (whose database open() reaches or reports NotFound).
  static bool exists(const std::filesystem::path& location);
  // How every Store opened from now on waits for a universe another process is writing (the CLI
  // sets it from --wait); by default 60 s, silently.
  static void wait_when_busy(BusyWait wait);
  Store(Store&&) noexcept;
  Store& operator=(Store&&) noexcept;
  ~Store();

  // Runs `work` in one write transaction; rolls back and rethrows when it throws. A call inside
  // another one is a savepoint: its failure undoes only its own work (import --keep-going).
  void transaction(const std::function<void()>& work);

  // Adds what the universe lacks of `recipe` and records the source and its occurrences.
  // The recipe's values need not be canonical. Call inside transaction() (else it opens one).
  // Error(BadInput) when a label breaks src/model/input_text.h's rules: nothing is merged.
  MergeReport merge(const Recipe& recipe);

  StoreStats stats(size_t top = 10);
  std::vector<RecipeSummary> recipes();
  // Units in source order, canonical; of several sources so named, the newest (of `kind` when given).
  std::optional<Recipe> recipe(std::string_view name, std::string_view kind = "");
  std::vector<SourceRecord> sources();                   // oldest first
  std::vector<SourceRecord> sources(std::string_view name);  // those of one recipe name, oldest first
  std::optional<StoredUnit> unit(int64_t id);
  std::optional<StoredObject> object(int64_t id);
  std::vector<SearchHit> search(std::string_view text);
  // The whole universe; on SQLite from its snapshot, one row (src/store/universe_snapshot.h).
  Universe universe();
  NextFoonIds next_foon_ids();
  // Each unit's first occurrence (by source, then position), by unit id.
  std::unordered_map<int64_t, UnitSpan> first_spans();

  // Copies this universe into `target`, which must be empty (BadInput otherwise), exactly: every
  // row with its id, time and details, from one snapshot, in one transaction of the target (SQLite
  // and PostgreSQL either way). Returns the number of rows copied.
  size_t copy_into(Store& target);

  struct Impl;  // opaque; named here so that src/store's own helpers can use it

 private:
  explicit Store(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace foonkb
