// Opening, transactions and merge. Merging is the hot path of import: every lookup goes through
// a key->id cache first, and a database that was empty when the transaction began needs no
// lookups at all (caches_complete). Such a bulk merge also builds the secondary and key indexes
// only before commit, from the finished tables (deferred indexes): one sort per index instead of
// a random B-tree insert per row. Uniqueness is kept by the caches meanwhile and checked again by
// the unique indexes when they are built; a failure there rolls the whole transaction back.
// Foreign keys are handled the same way: off for a bulk merge, checked all at once before commit.
#include "src/store/store.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <unordered_set>

#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/input_text.h"
#include "src/store/postgresql.h"
#include "src/store/sqlite.h"
#include "src/store/store_impl.h"
#include "embedded/foonkb/sql_pg.h"

namespace foonkb {
namespace {

// The number after the last `marker` in `schema`, 0 when there is none.
int64_t version_in(std::string_view schema, std::string_view marker) {
  const size_t at = schema.rfind(marker);
  int64_t version = 0;
  if (at != std::string_view::npos) {
    const char* begin = schema.data() + at + marker.size();
    std::from_chars(begin, schema.data() + schema.size(), version);
  }
  return version;
}

// The schema version is schema.sql's "PRAGMA user_version = N;"; queries/pg/schema.sql says the
// same N in its comment on table source.
int64_t expected_schema_version() {
  const int64_t version = version_in(sql::schema.text, "PRAGMA user_version = ");
  if (version <= 0) throw Error(ErrorKind::Failed, "schema.sql does not set PRAGMA user_version");
  if (version_in(sql_pg::schema.text, "foonkb schema version ") != version)
    throw Error(ErrorKind::Failed, "queries/pg/schema.sql is not of schema.sql's version " + std::to_string(version));
  return version;
}

// BEGIN of a write transaction, with the universe's write lock.
void begin_locked(Store::Impl& impl) {
  impl.execute(sql::transaction_begin);
  impl.database->lock_for_writing();
}

// The one older version a store upgrades in place when it opens it (queries/schema_upgrade_from_3.sql,
// in one write transaction); any other version is refused.
constexpr int64_t kUpgradableVersion = 3;

bool upgradable(int64_t version) { return version == kUpgradableVersion && expected_schema_version() == kUpgradableVersion + 1; }

void refuse_other_version(int64_t version, const std::string& file) {
  const int64_t expected = expected_schema_version();
  if (version != 0 && version != expected && !upgradable(version))
    throw Error(ErrorKind::BadInput,
                "database schema version " + std::to_string(version) + ", but this foonkb reads version " +
                    std::to_string(expected) + " only; use a database made by this version",
                {file});
}

// Another program's SQLite file, or a foonkb database of another version: refused by reading its
// header and schema table only.
void refuse_foreign_database(Store::Impl& impl) {
  const std::string file = impl.database->location();
  // One snapshot: another process may be creating the schema meanwhile.
  const auto [version, tables] = impl.read_snapshot([&] {
    return std::pair{impl.statement(sql::schema_version).find_integer().value_or(0),
                     impl.statement(sql::table_count).find_integer().value_or(0)};
  });
  if (version == 0 && tables > 0)
    throw Error(ErrorKind::BadInput, "not a foonkb database: it has " + std::to_string(tables) + " tables but no schema version",
                {file});
  refuse_other_version(version, file);
}

void check_or_create_schema(Store::Impl& impl) {
  const int64_t expected = expected_schema_version();
  const std::string file = impl.database->location();
  int64_t version = impl.statement(sql::schema_version).find_integer().value_or(0);
  if (version == 0 || upgradable(version)) {
    const bool upgrading = version != 0;
    try {
      begin_locked(impl);
    } catch (const Error& error) {
      if (!upgrading) throw;
      throw Error(error.kind(), "upgrading database schema version " + std::to_string(version) + " to " +
                                    std::to_string(expected) + ": " + error.message(), {file});
    }
    try {
      // Checked again under the write lock: another process may have created or upgraded it meanwhile.
      version = impl.statement(sql::schema_version).find_integer().value_or(0);
      const int64_t tables = impl.statement(sql::table_count).find_integer().value_or(0);
      if (version == 0 && tables > 0)
        throw Error(ErrorKind::BadInput,
                    "not a foonkb database: it has " + std::to_string(tables) + " tables but no schema version",
                    {file});
      if (version == 0) {
        impl.execute(sql::schema);
        version = expected;
      } else if (upgradable(version)) {
        impl.execute(sql::schema_upgrade_from_3);
        version = expected;
      }
      impl.execute(sql::transaction_commit);
    } catch (...) {
      impl.execute(sql::transaction_rollback);
      throw;
    }
  }
  refuse_other_version(version, file);
}

// The explicit indexes by name, with their CREATE statements.
std::map<std::string, std::string> index_definitions(Store::Impl& impl) {
  std::map<std::string, std::string> definitions;
  impl.statement(sql::index_definitions).rows([&](db::Statement& row) { definitions.emplace(row.text(0), row.text(1)); });
  return definitions;
}

void defer_indexes(Store::Impl& impl) {
  const auto before = index_definitions(impl);
  impl.execute(sql::bulk_indexes_drop);
  const auto after = index_definitions(impl);
  for (const auto& [name, definition] : before)
    if (!after.count(name)) impl.deferred_indexes.push_back(definition);
}

// Database lookups need the indexes, so this runs before commit and whenever the caches are dropped.
void build_deferred_indexes(Store::Impl& impl) {
  std::vector<std::string> definitions;
  definitions.swap(impl.deferred_indexes);
  for (const std::string& definition : definitions) impl.database->execute(definition, "deferred index build");
}

// Each table the merge caches, in queries/highest_ids.sql's order, with the query of its rows
// above an id and, for a vocabulary, its rows known to have their dataset id.
struct CachedTable {
  Store::Impl::KeyTable Store::Impl::*table;
  const EmbeddedText& rows_after;
  std::unordered_set<int64_t> Store::Impl::*with_foon_id;  // nullptr but for the vocabularies
};
const CachedTable kCachedTables[] = {
    {&Store::Impl::object_labels, sql::object_label_rows_after, &Store::Impl::object_labels_with_foon_id},
    {&Store::Impl::state_labels, sql::state_label_rows_after, &Store::Impl::state_labels_with_foon_id},
    {&Store::Impl::motion_labels, sql::motion_label_rows_after, &Store::Impl::motion_labels_with_foon_id},
    {&Store::Impl::states, sql::state_rows_after, nullptr},
    {&Store::Impl::objects, sql::object_node_rows_after, nullptr},
    {&Store::Impl::units, sql::unit_rows_after, nullptr},
};

// PostgreSQL: a key lookup is a round trip, counted as the cost of reading this many rows of a scan
// of the key tables (an estimate: a round trip against one row's share of a streamed result).
constexpr size_t kRowsPerLookup = 20;

// Adds to the caches every row above each table's highest id (0 with `every_row`).
void cache_rows_above(Store::Impl& impl, bool every_row) {
  for (const CachedTable& cached : kCachedTables) {
    Store::Impl::KeyTable& table = impl.*cached.table;
    impl.statement(cached.rows_after).start().bind(1, every_row ? int64_t{0} : table.highest_id).rows([&](db::Statement& row) {
      table.ids.insert(row.text(1), row.integer(0));
      if (cached.with_foon_id && row.integer(2) != 0) (impl.*cached.with_foon_id).insert(row.integer(0));
    });
  }
}

// Under the write lock: where the ids of this transaction's new rows start.
void read_highest_ids(Store::Impl& impl) {
  impl.statement(sql::highest_ids).rows([&](db::Statement& row) {
    for (size_t i = 0; i < std::size(kCachedTables); ++i) (impl.*kCachedTables[i].table).highest_id = row.integer(static_cast<int>(i));
  });
}

// PostgreSQL keeps its caches complete once it has them: another writer's rows are the ones above
// the ids this Store last knew (ids are given under the write lock), so a commit elsewhere costs
// reading those rows only. A Store reads the key tables whole when the lookups it has made so far
// would have paid for that (the better of the two choices at most twice over), so that a small
// merge into a large universe looks its few keys up and a long-running importer reads once.
void begin_postgresql_caches(Store::Impl& impl, bool changed_elsewhere) {
  if (changed_elsewhere) {
    if (impl.caches_complete)
      cache_rows_above(impl, false);
    else
      impl.drop_caches();
  }
  read_highest_ids(impl);
  if (impl.caches_complete) return;
  int64_t rows = 0;
  for (const CachedTable& cached : kCachedTables) rows += (impl.*cached.table).highest_id;
  if (static_cast<int64_t>(impl.lookups * kRowsPerLookup) < rows) return;
  impl.drop_caches();
  cache_rows_above(impl, true);
  impl.caches_complete = true;
}

// At the start of a write transaction: are the caches still valid, are they complete? Returns
// whether this is a bulk merge (the database has no object node yet).
bool begin_caches(Store::Impl& impl, bool may_defer_indexes) {
  // Another connection's commit makes cached ids stale (its rows are unknown to the caches).
  const int64_t version = impl.statement(sql::data_version).find_integer().value_or(0);
  const bool changed_elsewhere = version != impl.data_version;
  impl.data_version = version;
  if (impl.postgresql()) {
    begin_postgresql_caches(impl, changed_elsewhere);
    return false;
  }
  if (changed_elsewhere) impl.drop_caches();
  read_highest_ids(impl);
  if (!impl.objects.ids.empty()) return false;
  impl.caches_complete = impl.statement(sql::object_node_count).find_integer() == 0;
  if (impl.caches_complete && may_defer_indexes) defer_indexes(impl);  // rebuilding them costs only this transaction's rows
  return impl.caches_complete;
}

// Begins the outermost write transaction. A bulk merge checks foreign keys once, before commit
// (check_foreign_keys), instead of at every insert: a parent lookup per reference costs a fifth of
// a bulk merge's time. PRAGMA foreign_keys changes only outside a transaction, so it is switched
// off before BEGIN when the transaction may be a bulk one (the caches are empty), and when it
// turns out not to be, the empty transaction is ended and begun again with them on.
// PostgreSQL keeps its indexes and checks every reference: dropping an index would lock readers
// out for the whole merge.
void begin_write(Store::Impl& impl) {
  if (impl.postgresql()) {
    begin_locked(impl);
    begin_caches(impl, false);
    return;
  }
  const bool may_be_bulk = impl.objects.ids.empty();
  impl.execute(may_be_bulk ? sql::foreign_keys_off : sql::foreign_keys_on);
  begin_locked(impl);
  impl.foreign_keys_deferred = begin_caches(impl, true);
  if (may_be_bulk && !impl.foreign_keys_deferred) {
    impl.execute(sql::transaction_rollback);  // nothing was written yet
    impl.execute(sql::foreign_keys_on);
    begin_locked(impl);
    begin_caches(impl, true);
  }
}

// Before a bulk merge commits: the references it did not check row by row.
void check_foreign_keys(Store::Impl& impl) {
  if (!impl.foreign_keys_deferred) return;
  std::string violation;
  impl.statement(sql::foreign_key_check).rows([&](db::Statement& row) {
    if (violation.empty())
      violation = "a row of " + row.text(0) + " (rowid " + row.text(1) + ") refers to a missing row of " + row.text(2);
  });
  if (!violation.empty()) throw Error(ErrorKind::Failed, "foreign key violation: " + violation, {impl.database->location()});
}

// After the outermost transaction, committed or not: foreign keys back on for whatever comes next.
void end_write(Store::Impl& impl) {
  if (!impl.foreign_keys_deferred) return;
  impl.foreign_keys_deferred = false;
  try {
    impl.execute(sql::foreign_keys_on);
  } catch (...) {  // begin_write sets them again before every write transaction
  }
}

}  // namespace

Store::Store(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;
Store::~Store() = default;

namespace {

BusyWait& process_busy_wait() {
  static BusyWait wait;
  return wait;
}

}  // namespace

void Store::wait_when_busy(BusyWait wait) { process_busy_wait() = std::move(wait); }

bool Store::is_server_url(std::string_view location) { return pg::is_url(location); }

bool Store::exists(const std::filesystem::path& location) {
  return is_server_url(location.string()) || std::filesystem::exists(location);
}

Store Store::open(const std::filesystem::path& path) {
  std::unique_ptr<Impl> impl;
  if (pg::is_url(path.string())) {
    auto database = pg::Database::open(path.string());
    database->wait_when_busy(process_busy_wait());
    impl = std::make_unique<Impl>(std::move(database));
  } else {
    auto database = std::make_unique<sqlite::Database>(sqlite::Database::open(path));
    database->wait_when_busy(process_busy_wait());
    impl = std::make_unique<Impl>(std::move(database));
  }
  // Read-only first: connection_setup switches the file to WAL, which must not happen to a file
  // that is refused.
  refuse_foreign_database(*impl);
  impl->execute(sql::connection_setup);
  check_or_create_schema(*impl);
  return Store(std::move(impl));
}

void Store::transaction(const std::function<void()>& work) {
  Impl& impl = *impl_;
  const bool outermost = impl.depth == 0;
  if (!outermost) impl.execute(sql::savepoint_begin);
  ++impl.depth;
  try {
    if (outermost) begin_write(impl);
    work();
    impl.database->finish_sent();  // a failure of work's last statements belongs to work
  } catch (...) {
    --impl.depth;
    impl.drop_caches();  // they may hold ids of rows that are now gone
    try {
      impl.execute(outermost ? sql::transaction_rollback : sql::savepoint_rollback);
    } catch (...) {  // SQLite may have rolled back already (or BEGIN failed); the first error is the one to report
    }
    if (outermost) {
      impl.deferred_indexes.clear();  // the rollback restored them
      end_write(impl);
    } else {
      build_deferred_indexes(impl);  // the rest of the transaction looks keys up in the database
      try {
        read_highest_ids(impl);  // the rolled-back rows' ids are free again
      } catch (...) {
      }
    }
    throw;
  }
  --impl.depth;
  if (!outermost) {
    impl.execute(sql::savepoint_release);
    return;
  }
  try {
    build_deferred_indexes(impl);
    check_foreign_keys(impl);
    if (!impl.postgresql()) refresh_universe_snapshot(impl);
    if (impl.postgresql()) {
      impl.execute(sql_pg::identities_continue);  // the identity columns continue after the merge's ids
      // This transaction's own writes change PostgreSQL's data version: the caches hold them.
      impl.data_version = impl.statement(sql::data_version).find_integer().value_or(0);
    }
    impl.execute(sql::transaction_commit);
  } catch (...) {
    impl.drop_caches();
    impl.deferred_indexes.clear();
    try {
      impl.execute(sql::transaction_rollback);
    } catch (...) {
    }
    end_write(impl);
    throw;
  }
  end_write(impl);
}

namespace {

// Insert-or-get by canonical key: the cache, then (unless the caches are complete) the database,
// then `insert`, which returns the new row id.
template <class Insert>
int64_t find_or_insert(Store::Impl& impl, Store::Impl::KeyTable& table, const std::string& key,
                       const EmbeddedText& find_query, Insert&& insert) {
  std::optional<int64_t> id = table.ids.find(key);
  if (id) return *id;
  if (!impl.caches_complete) {
    id = impl.statement(find_query).start().bind(1, key).find_integer();
    ++impl.lookups;
  }
  if (!id) id = insert();
  table.ids.insert(key, *id);
  return *id;
}

struct Vocabulary {
  Store::Impl::KeyTable Store::Impl::*table;
  std::unordered_set<int64_t> Store::Impl::*with_foon_id;
  const EmbeddedText& find;
  const EmbeddedText& insert;
  const EmbeddedText& fill_foon_id;
};
constexpr Vocabulary kObjectLabels{&Store::Impl::object_labels, &Store::Impl::object_labels_with_foon_id,
                                   sql::object_label_find, sql::object_label_insert, sql::object_label_foon_id_fill};
constexpr Vocabulary kStateLabels{&Store::Impl::state_labels, &Store::Impl::state_labels_with_foon_id,
                                  sql::state_label_find, sql::state_label_insert, sql::state_label_foon_id_fill};
constexpr Vocabulary kMotionLabels{&Store::Impl::motion_labels, &Store::Impl::motion_labels_with_foon_id,
                                   sql::motion_label_find, sql::motion_label_insert, sql::motion_label_foon_id_fill};

class Merger {
 public:
  Merger(Store::Impl& impl, MergeReport& report) : impl_(impl), report_(report) {}

  // The label's row; a dataset id fills the row's when it has none yet (the first one given wins).
  int64_t label_id(const Vocabulary& vocabulary, const std::string& label, int foon_id) {
    auto& with_foon_id = impl_.*vocabulary.with_foon_id;
    Store::Impl::KeyTable& table = impl_.*vocabulary.table;
    const int64_t id = find_or_insert(impl_, table, label, vocabulary.find, [&] {
      const int64_t inserted = table.next_id();
      auto& insert = impl_.statement(vocabulary.insert).start().bind(1, inserted).bind(2, label);
      if (foon_id >= 0) insert.bind(3, int64_t{foon_id});
      insert.run();
      if (foon_id >= 0) with_foon_id.insert(inserted);
      return inserted;
    });
    if (foon_id >= 0 && with_foon_id.insert(id).second)
      impl_.statement(vocabulary.fill_foon_id).start().bind(1, id).bind(2, int64_t{foon_id}).run();
    return id;
  }

  int64_t state_id(const State& state) {
    const std::string key = state_key(state);
    return find_or_insert(impl_, impl_.states, key, sql::state_find, [&] {
      const int64_t label = label_id(kStateLabels, state.label, state.foon_id);
      const int64_t related = state.related.empty() ? 0 : label_id(kObjectLabels, state.related, -1);
      const int64_t id = impl_.states.next_id();
      auto& insert = impl_.statement(sql::state_insert).start().bind(1, id).bind(2, label).bind(4, key);
      if (related != 0) insert.bind(3, related);
      insert.run();
      for (const std::string& ingredient : state.ingredients)  // a set: canonicalize made it unique
        impl_.statement(sql::state_ingredient_insert).start().bind(1, id).bind(2, label_id(kObjectLabels, ingredient, -1)).run();
      return id;
    });
  }

  int64_t object_id(const ObjectNode& node) {
    const std::string key = object_key(node);
    return find_or_insert(impl_, impl_.objects, key, sql::object_node_find, [&] {
      const int64_t label = label_id(kObjectLabels, node.label, node.foon_id);
      std::vector<int64_t> states;
      states.reserve(node.states.size());
      for (const State& state : node.states) states.push_back(state_id(state));
      const int64_t id = impl_.objects.next_id();
      impl_.statement(sql::object_node_insert).start().bind(1, id).bind(2, label).bind(3, key).run();
      for (int64_t state : states) impl_.statement(sql::object_node_state_insert).start().bind(1, id).bind(2, state).run();
      ++report_.objects_new;
      return id;
    });
  }

  // One side of a unit as (object id, in-motion) in first-seen order, without repeats.
  using Side = std::vector<std::pair<int64_t, bool>>;
  Side side(const std::vector<UnitObject>& objects) {
    Side result;
    result.reserve(objects.size());
    for (const UnitObject& object : objects) {
      std::pair<int64_t, bool> entry{object_id(object.node), object.in_motion};
      if (std::find(result.begin(), result.end(), entry) == result.end()) result.push_back(entry);
    }
    return result;
  }

  static void append_key(std::string& key, Side side) {
    std::sort(side.begin(), side.end());
    for (size_t i = 0; i < side.size(); ++i) {
      if (i) key += ',';
      key += side[i].second ? "1:" : "0:";
      key += std::to_string(side[i].first);
    }
  }

  int64_t unit_id(const FunctionalUnit& unit) {
    const int64_t motion = label_id(kMotionLabels, unit.motion, unit.motion_foon_id);
    const Side inputs = side(unit.inputs), outputs = side(unit.outputs);
    std::string key = std::to_string(motion);
    key += '#';
    append_key(key, inputs);
    key += '#';
    append_key(key, outputs);
    return find_or_insert(impl_, impl_.units, key, sql::unit_find, [&] {
      const int64_t id = impl_.units.next_id();
      impl_.statement(sql::unit_insert).start().bind(1, id).bind(2, motion).bind(3, key).run();
      auto add = [&](const Side& objects, std::string_view role) {
        for (size_t i = 0; i < objects.size(); ++i)
          impl_.statement(sql::unit_object_insert)
              .start()
              .bind(1, id)
              .bind(2, role)
              .bind(3, static_cast<int64_t>(i))
              .bind(4, objects[i].first)
              .bind(5, int64_t{objects[i].second})
              .run();
      };
      add(inputs, "input");
      add(outputs, "output");
      ++report_.units_new;
      return id;
    });
  }

  void goals(int64_t source, const std::vector<UnitObject>& objects) {
    for (const UnitObject& object : objects)
      if (object.category_tag)
        impl_.statement(sql::source_goal_insert).start().bind(1, source).bind(2, object_id(object.node)).bind(3, *object.category_tag).run();
  }

 private:
  Store::Impl& impl_;
  MergeReport& report_;
};

}  // namespace

MergeReport Store::merge(const Recipe& recipe) {
  Impl& impl = *impl_;
  MergeReport report;
  // The last guard: what the FOON text export could not write back never enters the universe.
  if (auto problem = recipe_label_problem(recipe))
    throw Error(ErrorKind::BadInput, "not merged: " + *problem, {recipe.source.path});
  if (impl.depth == 0) {
    transaction([&] { report = merge(recipe); });
    return report;
  }
  report.units_seen = recipe.units.size();
  const Source& source = recipe.source;
  if (auto known = impl.statement(sql::source_find).start().bind(1, source.kind).bind(2, source.content_hash).find_integer()) {
    report.source_was_known = true;
    report.source_id = *known;
    return report;
  }
  report.source_id = impl.statement(sql::source_insert)
      .start()
      .bind(1, source.kind)
      .bind(2, source.name)
      .bind(3, source.path)
      .bind(4, source.content_hash)
      .bind(5, source.details_json.empty() ? std::string_view("{}") : std::string_view(source.details_json))
      .insert();

  Merger merger(impl, report);
  for (size_t position = 0; position < recipe.units.size(); ++position) {
    const UnitOccurrence& occurrence = recipe.units[position];
    FunctionalUnit unit = occurrence.unit;
    canonicalize(unit);
    const int64_t unit_id = merger.unit_id(unit);
    merger.goals(report.source_id, unit.inputs);
    merger.goals(report.source_id, unit.outputs);
    const UnitSpan& span = occurrence.span;
    impl.statement(sql::occurrence_insert)
        .start()
        .bind(1, report.source_id)
        .bind(2, static_cast<int64_t>(position))
        .bind(3, unit_id)
        .bind(4, int64_t{span.line})
        .bind(5, span.start_raw)
        .bind(6, span.end_raw)
        .bind(7, span.start_seconds)
        .bind(8, span.end_seconds)
        .run();
  }
  return report;
}

}  // namespace foonkb
