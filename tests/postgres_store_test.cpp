// The store on PostgreSQL gives what it gives on SQLite: the same scenarios run on both backends
// and their universes compare equal (canonical keys, counts, provenance, reads), on the private
// test server (tests/support/postgres.h).
#include <catch2/catch.hpp>

#include <algorithm>

#include "importers/foon_text.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/corpus.h"
#include "tests/support/postgres.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/store_recipes.h"
#include "tests/support/store_scenarios.h"
#include "tests/support/universes.h"
#include "tests/postgres/universe_description.h"

using namespace foonkb;
using test::kCut;
using test::kFry;
using test::kServe;
using test::recipe_from_text;

namespace {

// A SQLite file and a PostgreSQL database, both new, for one scenario.
struct Backends {
  std::string sqlite, postgresql;
};
Backends fresh_backends(const std::string& name) {
  return {(test::scratch_folder("postgres_store/" + name) / "kb.db").string(), test::fresh_postgres_database(name)};
}

void run_on_both(const std::string& name, const std::function<void(Store&)>& scenario) {
  const Backends backends = fresh_backends(name);
  Store sqlite = Store::open(backends.sqlite);
  Store postgresql = Store::open(backends.postgresql);
  scenario(sqlite);
  scenario(postgresql);
  CHECK(test::description(postgresql) == test::description(sqlite));
}

}  // namespace

TEST_CASE("the project recipes merged on PostgreSQL give the universe they give on SQLite") {
  run_on_both("project_recipes", [](Store& store) {
    for (const char* name : {"gyudon", "peanut_butter_sandwich", "miso_soup", "scrambled_eggs"}) {
      const MergeReport report = store.merge(test::project_foon_recipe(name));
      CHECK_FALSE(report.source_was_known);
    }
    CHECK(store.stats().occurrences == 20);
  });
}

TEST_CASE("the FOON corpus imported on PostgreSQL gives the universe it gives on SQLite") {
  const auto files = test::corpus_files(test::corpus_folder());
  run_on_both("corpus", [&](Store& store) {
    store.transaction([&] {
      for (const auto& file : files) store.merge(read_foon_text(file).recipe);
    });
  });
}

TEST_CASE("on PostgreSQL merging is exact: re-importing adds nothing, shared units are recorded once with every occurrence") {
  run_on_both("exact_merge", [](Store& store) {
    const MergeReport a = store.merge(recipe_from_text("a", kCut + kFry));
    const MergeReport b = store.merge(recipe_from_text("b", kCut + kFry + kServe));
    CHECK(a.units_new == 2);
    CHECK(b.units_new == 1);
    CHECK(b.objects_new == 1);
    const MergeReport again = store.merge(recipe_from_text("a", kCut + kFry));
    CHECK(again.source_was_known);
    CHECK(again.source_id == a.source_id);
    store.merge(recipe_from_text("c", "O1\tBowl\t0\nS2\tcontains\t{salt, pepper}\nO3\tspoon\t1\nM4\tmix\nO1\tbowl\t0\nS5\tmixed\n//\n"));
    const MergeReport d = store.merge(recipe_from_text("d", "O3\tspoon\t1\nO1\tbowl\t0\nS2\tcontains\t{ Pepper ,salt,}\nM4\tMix\nO1\tbowl\t0\nS5\tmixed\n//\n"));
    CHECK(d.units_new == 0);
    CHECK(d.objects_new == 0);
    const StoreStats stats = store.stats();
    CHECK(stats.units == 4);
    CHECK(stats.occurrences == 7);
    const Universe universe = store.universe();
    const auto cut = store.unit(universe.units[0].id);
    REQUIRE(cut);
    CHECK(cut->unit.motion == "cut");
    CHECK(cut->occurrences.size() == 2);
    const auto onion = store.object(universe.object_ids[test::index_of(universe, "onion | sliced")]);
    REQUIRE(onion);
    CHECK(onion->made_by.size() == 1);
    CHECK(onion->used_by.size() == 1);
  });
}

TEST_CASE("on PostgreSQL a failing transaction leaves the universe as it was, a failed savepoint only its own work") {
  run_on_both("rollback", [](Store& store) { test::check_rollbacks(store, [&] { return test::description(store); }); });
}

TEST_CASE("on PostgreSQL another connection's commit does not confuse the caches") {
  const std::string url = test::fresh_postgres_database("two_connections");
  Store first = Store::open(url);
  Store second = Store::open(url);
  first.merge(recipe_from_text("a", kCut));
  second.merge(recipe_from_text("b", kFry));
  // first's caches were complete (an empty universe): it reads b's rows, above the ids it knew.
  const MergeReport c = first.merge(recipe_from_text("c", kFry + kServe));
  CHECK(c.units_new == 1);
  CHECK(first.stats().units == 3);
  CHECK(second.stats().units == 3);
  // second looked its keys up, which pays for reading the small universe whole: it knows c's units.
  CHECK(second.merge(recipe_from_text("d", kServe + kCut)).units_new == 0);
  CHECK(first.merge(recipe_from_text("e", kCut + "O30\tegg\t0\nM31\tcrack\nO30\tegg\t0\nS32\tcracked\n//\n")).units_new == 1);
  CHECK(second.merge(recipe_from_text("f", "O30\tegg\t0\nM31\tcrack\nO30\tegg\t0\nS32\tcracked\n//\n")).units_new == 0);
  CHECK(second.stats().units == 4);
  CHECK(second.stats().recipes == 6);
  // The merge gives ids itself; the identity columns continue after them, for anyone inserting by hand.
  for (const char* table : {"object_label", "state_label", "motion_label", "state", "object_node", "functional_unit", "source"})
    CHECK(test::postgres_value(url, std::string("SELECT nextval(pg_get_serial_sequence('") + table + "', 'id')) > max(id) FROM " +
                                        table) == "t");
}

TEST_CASE("on PostgreSQL a write sent without waiting that fails fails its merge, which leaves the universe as it was") {
  const std::string url = test::fresh_postgres_database("failed_write");
  Store store = Store::open(url);
  store.merge(recipe_from_text("a", kCut));
  const std::string before = test::description(store);
  test::postgres_value(url, "ALTER TABLE object_node ADD CONSTRAINT no_eggs CHECK (key NOT LIKE 'egg%')");
  const std::string egg = "O20\tegg\t0\nM21\tcrack\nO20\tegg\t0\nS22\tcracked\n//\n";
  CHECK_THROWS_WITH(store.merge(recipe_from_text("b", kFry + egg)),
                    Catch::Contains("object_node_insert") && Catch::Contains("no_eggs"));
  CHECK(test::description(store) == before);
  // In a savepoint (import --keep-going), only the failed file's work is undone.
  store.transaction([&] {
    CHECK_THROWS_WITH(store.transaction([&] { store.merge(recipe_from_text("b", kFry + egg)); }), Catch::Contains("no_eggs"));
    store.merge(recipe_from_text("c", kFry));
  });
  CHECK(store.stats().recipes == 2);
  CHECK(store.stats().units == 2);
  CHECK(store.merge(recipe_from_text("d", kServe)).units_new == 1);
}

TEST_CASE("on PostgreSQL the schema is created once and versioned: another version or a foreign database is refused") {
  const std::string url = test::fresh_postgres_database("schema_version");
  Store::open(url).merge(recipe_from_text("a", kCut));
  CHECK(Store::open(url).stats().units == 1);  // opened again: the schema is there, nothing is lost
  CHECK(test::postgres_value(url, "SELECT obj_description('source'::regclass, 'pg_class')") == "foonkb schema version 4");
  // Version 3 differs only on SQLite: upgraded in place when opened.
  test::postgres_value(url, "COMMENT ON TABLE source IS 'foonkb schema version 3'");
  CHECK(Store::open(url).stats().units == 1);
  CHECK(test::postgres_value(url, "SELECT obj_description('source'::regclass, 'pg_class')") == "foonkb schema version 4");
  test::postgres_value(url, "COMMENT ON TABLE source IS 'foonkb schema version 2'");
  try {
    Store::open(url);
    FAIL("a database of another version was opened");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK_THAT(error.what(), Catch::Contains("version 2") && Catch::Contains("version 4"));
  }
  const std::string foreign = test::fresh_postgres_database("foreign_database");
  test::postgres_value(foreign, "CREATE TABLE t (x integer)");
  try {
    Store::open(foreign);
    FAIL("a foreign database was opened");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK_THAT(error.what(), Catch::Contains("not a foonkb database"));
  }
  CHECK(test::postgres_value(foreign, "SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'") == "1");
}

TEST_CASE("a PostgreSQL server that cannot be reached is NotFound, naming the URL without its password") {
  try {
    Store::open("postgresql://someone:secret@/nowhere?host=/nonexistent-socket-folder");
    FAIL("opened a database on no server");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::NotFound);
    CHECK_THAT(error.where().file, !Catch::Contains("secret") && Catch::Contains("someone@"));
  }
}
