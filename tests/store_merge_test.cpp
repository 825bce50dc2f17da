// The SQLite store: schema version, transactions, merge identity and provenance, reads back.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <algorithm>

#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/store/store.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/store_recipes.h"
#include "tests/support/store_scenarios.h"
#include "tests/support/universes.h"

using namespace foonkb;
using test::kCut;
using test::kFry;
using test::kServe;
using test::recipe_from_text;

namespace {

void set_user_version(const std::filesystem::path& path, int version) {
  sqlite3* db = nullptr;
  sqlite3_open(path.string().c_str(), &db);
  sqlite3_exec(db, ("PRAGMA user_version = " + std::to_string(version)).c_str(), nullptr, nullptr, nullptr);
  sqlite3_close(db);
}

// "name: CREATE ..." of every index of the file, by name.
std::string index_definitions(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  std::string text;
  auto append = [](void* out, int, char** values, char**) {
    *static_cast<std::string*>(out) += std::string(values[0]) + ": " + (values[1] ? values[1] : "(implicit)") + "\n";
    return 0;
  };
  sqlite3_exec(db, "SELECT name, sql FROM sqlite_schema WHERE type = 'index' ORDER BY name", append, &text, nullptr);
  sqlite3_close(db);
  return text;
}

// The first value `sql` gives, or "error" when it fails.
std::string first_value(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(path.string().c_str(), &db);
  std::string value;
  auto keep = [](void* out, int, char** values, char**) {
    *static_cast<std::string*>(out) = values[0] ? values[0] : "NULL";
    return 1;  // one row is enough
  };
  const int code = sqlite3_exec(db, sql.c_str(), keep, &value, nullptr);
  sqlite3_close(db);
  return code == SQLITE_OK || code == SQLITE_ABORT ? value : "error";
}

}  // namespace

TEST_CASE("a merge into an empty database builds its indexes and checks its references before commit, and still finds rows after a failed savepoint") {
  const auto folder = test::scratch_folder("store_deferred_indexes");
  { Store::open(folder / "schema.db"); }
  const std::string schema_indexes = index_definitions(folder / "schema.db");
  CHECK(schema_indexes.find("object_node_by_key: CREATE UNIQUE INDEX") != std::string::npos);

  const auto path = folder / "kb.db";
  auto store = Store::open(path);
  store.transaction([&] {
    store.merge(recipe_from_text("a", kCut));
    CHECK_THROWS(store.transaction([&] {  // drops the caches: later merges look keys up in the database
      store.merge(recipe_from_text("d", "O20\tegg\t0\nM21\tcrack\nO20\tegg\t0\nS22\tcracked\n//\n"));
      throw Error(ErrorKind::BadInput, "bad");
    }));
    const MergeReport b = store.merge(recipe_from_text("b", kFry));
    CHECK(b.objects_new == 2);  // pan, fried onion in pan; sliced onion was found in the database
    CHECK(b.units_new == 1);
  });
  CHECK(index_definitions(path) == schema_indexes);
  CHECK(store.stats().units == 2);
  CHECK(store.stats().object_nodes == 5);  // whole onion, knife, sliced onion, pan, fried onion
  // The rebuilt unique indexes hold: a second row with a unit's key is refused.
  CHECK(first_value(path, "INSERT INTO functional_unit (motion_label_id, key) SELECT motion_label_id, key FROM functional_unit LIMIT 1") == "error");
  CHECK(first_value(path, "PRAGMA integrity_check") == "ok");
  CHECK(first_value(path, "PRAGMA foreign_key_check").empty());  // checked once before commit, not per row

  // A failed bulk merge leaves the empty database as it was, indexes included.
  const auto failed = folder / "failed.db";
  auto failing = Store::open(failed);
  const std::string before = test::database_dump(failed);
  CHECK_THROWS(failing.transaction([&] {
    failing.merge(recipe_from_text("a", kCut));
    throw Error(ErrorKind::BadInput, "the next file is bad");
  }));
  CHECK(test::database_dump(failed) == before);
  CHECK(index_definitions(failed) == schema_indexes);
  CHECK(failing.merge(recipe_from_text("a", kCut)).units_new == 1);
  CHECK(index_definitions(failed) == schema_indexes);
}

TEST_CASE("a new file gets the schema, another schema version is refused naming file and versions") {
  const auto folder = test::scratch_folder("store_version");
  const auto path = folder / "kb.db";
  { Store::open(path); }
  CHECK(std::filesystem::exists(path));
  { CHECK(Store::open(path).stats().recipes == 0); }  // reopens
  set_user_version(path, 99);
  try {
    Store::open(path);
    FAIL("a database of version 99 was opened");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == path.string());
    const std::string text = error.what();
    CHECK(text.find(path.string()) == 0);
    CHECK(text.find("version 99") != std::string::npos);
    CHECK(text.find("reads version 4") != std::string::npos);
  }
  // Not a database at all, and a database of something else.
  const auto junk = test::write_file(folder / "junk.db", std::string(4096, 'x'));
  CHECK_THROWS_AS(Store::open(junk), Error);
  try {
    Store::open(junk);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
  }
  sqlite3* other = nullptr;
  sqlite3_open((folder / "other.db").string().c_str(), &other);
  sqlite3_exec(other, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(other);
  try {
    Store::open(folder / "other.db");
    FAIL("a foreign database was opened");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(std::string(error.what()).find("not a foonkb database") != std::string::npos);
  }
}

TEST_CASE("merge is idempotent: re-importing adds nothing, its provenance is already there") {
  const auto path = test::scratch_folder("store_idempotent") / "kb.db";
  auto store = Store::open(path);
  const Recipe gyudon = test::project_foon_recipe("gyudon");
  MergeReport first = store.merge(gyudon);
  CHECK_FALSE(first.source_was_known);
  CHECK(first.units_seen == gyudon.units.size());
  CHECK(first.units_new == gyudon.units.size());
  CHECK(first.objects_new > 0);
  const std::string before = test::database_dump(path);
  MergeReport again = store.merge(test::project_foon_recipe("gyudon"));
  CHECK(again.source_was_known);
  CHECK(again.source_id == first.source_id);
  CHECK(again.units_new == 0);
  CHECK(again.objects_new == 0);
  CHECK(test::database_dump(path) == before);
}

TEST_CASE("recipes sharing units add only the new ones and record their own occurrences") {
  auto store = Store::open(test::scratch_folder("store_shared") / "kb.db");
  MergeReport a = store.merge(recipe_from_text("a", kCut + kFry));
  MergeReport b = store.merge(recipe_from_text("b", kCut + kFry + kServe));
  CHECK(a.units_new == 2);
  CHECK(b.units_new == 1);
  CHECK(b.objects_new == 1);  // only the dish is new; the fried onion in the pan is shared
  StoreStats stats = store.stats();
  CHECK(stats.units == 3);
  CHECK(stats.occurrences == 5);
  CHECK(stats.recipes == 2);
  Universe universe = store.universe();
  REQUIRE(universe.recipes.size() == 2);
  CHECK(universe.recipes[0].units == std::vector<size_t>{0, 1});
  CHECK(universe.recipes[1].units == std::vector<size_t>{0, 1, 2});
  REQUIRE(universe.recipes[1].goals.size() == 1);
  CHECK(universe.recipes[1].goals[0].category_tag == "7");
  CHECK(universe.objects[universe.recipes[1].goals[0].object].label == "dish");
  CHECK(universe.recipes[0].goals.empty());
  // The cut unit occurs in both recipes.
  auto cut = store.unit(universe.units[0].id);
  REQUIRE(cut);
  CHECK(cut->unit.motion == "cut");
  CHECK(cut->occurrences.size() == 2);
}

TEST_CASE("identity: ingredient sets, order of objects and states, label case do not make new nodes") {
  auto store = Store::open(test::scratch_folder("store_identity") / "kb.db");
  store.merge(recipe_from_text("a", "O1\tBowl\t0\nS2\tcontains\t{salt, pepper}\nO3\tspoon\t1\nM4\tmix\nO1\tbowl\t0\nS5\tmixed\nS2\tcontains\t{pepper,salt}\n//\n"));
  MergeReport b = store.merge(recipe_from_text(
      "b", "O3\tspoon\t1\nO1\tbowl\t0\nS2\tcontains\t{ Pepper ,salt,salt,}\nM4\tMix\nO1\tbowl\t0\nS2\tcontains\t[salt,pepper]\nS5\tmixed\n//\n"));
  CHECK(b.units_new == 0);
  CHECK(b.objects_new == 0);
  MergeReport c = store.merge(recipe_from_text("c", "O3\tspoon\t0\nO1\tbowl\t0\nS2\tcontains\t{pepper,salt}\nM4\tmix\nO1\tbowl\t0\nS5\tmixed\nS2\tcontains\t{pepper,salt}\n//\n"));
  CHECK(c.units_new == 1);  // the spoon is not in motion: another unit, same nodes
  CHECK(c.objects_new == 0);
}

TEST_CASE("a failing transaction leaves the database exactly as before") {
  const auto path = test::scratch_folder("store_rollback") / "kb.db";
  auto store = Store::open(path);
  test::check_rollbacks(store, [&] { return test::database_dump(path); });
}

TEST_CASE("another connection's commit does not confuse the caches") {
  const auto path = test::scratch_folder("store_two_connections") / "kb.db";
  auto first = Store::open(path);
  auto second = Store::open(path);
  first.merge(recipe_from_text("a", kCut));
  second.merge(recipe_from_text("b", kFry));  // second's caches were empty: it looks rows up
  MergeReport c = first.merge(recipe_from_text("c", kFry + kServe));  // first must see b's rows
  CHECK(c.units_new == 1);
  CHECK(first.stats().units == 3);
}

TEST_CASE("recipe() gives the units back in source order, canonical, with spans, tags and foon ids") {
  const auto folder = test::scratch_folder("store_recipe");
  auto store = Store::open(folder / "kb.db");
  const Recipe original = test::project_foon_recipe("gyudon");
  store.merge(original);
  auto stored = store.recipe("gyudon");
  REQUIRE(stored);
  CHECK(stored->source.kind == "foon-text");
  CHECK(stored->source.content_hash == original.source.content_hash);
  CHECK(test::unit_keys(*stored) == test::unit_keys(original));
  REQUIRE(stored->units.size() == original.units.size());
  for (size_t i = 0; i < original.units.size(); ++i) {
    CHECK(stored->units[i].span.position == static_cast<int>(i));
    CHECK(stored->units[i].span.line == original.units[i].span.line);
    CHECK(stored->units[i].span.start_raw == original.units[i].span.start_raw);
    CHECK(stored->units[i].span.start_seconds == original.units[i].span.start_seconds);
  }
  const UnitObject& goal = stored->units.back().unit.outputs.back();
  CHECK(goal.node.label == "rice bowl");
  REQUIRE(goal.category_tag);
  CHECK(*goal.category_tag == "5");
  CHECK(goal.node.foon_id == 903);
  CHECK(stored->units[0].unit.motion_foon_id == 20);
  CHECK(stored->units[0].unit.inputs[0].node.states[0].foon_id == 23);
  // Merged into a fresh store, the stored recipe gives the same universe.
  Recipe copy = *stored;
  copy.source.content_hash = "another";
  auto fresh = Store::open(folder / "fresh.db");
  fresh.merge(copy);
  CHECK(fresh.stats().units == store.stats().units);
  CHECK(fresh.stats().object_nodes == store.stats().object_nodes);
  CHECK(test::unit_keys(*fresh.recipe("gyudon")) == test::unit_keys(original));
  CHECK(!store.recipe("no such recipe"));
  CHECK(!store.unit(12345));
  CHECK(!store.object(12345));
}

TEST_CASE("stats, recipes, search and object read what was merged") {
  auto store = Store::open(test::scratch_folder("store_reads") / "kb.db");
  for (const char* name : {"gyudon", "peanut_butter_sandwich", "miso_soup", "scrambled_eggs"}) store.merge(test::project_foon_recipe(name));
  StoreStats stats = store.stats(3);
  CHECK(stats.recipes == 4);
  CHECK(stats.occurrences == 20);
  REQUIRE(stats.top_objects.size() == 3);
  CHECK(stats.top_objects[0].label == "frying pan");
  CHECK(stats.top_motions[0].label == "pour");
  auto recipes = store.recipes();
  REQUIRE(recipes.size() == 4);
  CHECK(recipes[0].name == "gyudon");
  CHECK(recipes[0].units == 9);
  CHECK(recipes[0].goals == std::vector<std::string>{"rice bowl|contains{beef,onion,rice,seasoning}"});

  auto hits = store.search("PEANUT Butter");
  auto has = [&](const std::string& kind, const std::string& text) {
    return std::any_of(hits.begin(), hits.end(), [&](const SearchHit& hit) { return hit.kind == kind && hit.text == text; });
  };
  CHECK(has("recipe", "peanut_butter_sandwich"));
  CHECK(has("object", "peanut butter|in[jar]"));
  hits = store.search("slic");
  CHECK(has("state", "sliced"));
  CHECK(has("motion", "slice"));
  const auto slice = std::find_if(hits.begin(), hits.end(), [](const SearchHit& hit) { return hit.kind == "motion" && hit.text == "slice"; });
  REQUIRE(slice != hits.end());
  CHECK(slice->units == 1);
  CHECK(store.search("50%_off").empty());  // wildcards are taken literally

  Universe universe = store.universe();
  const auto onion = std::find_if(universe.objects.begin(), universe.objects.end(), [](const ObjectNode& node) {
    return object_key(node) == "onion|on[cutting board]|sliced";
  });
  REQUIRE(onion != universe.objects.end());
  auto object = store.object(universe.object_ids[static_cast<size_t>(onion - universe.objects.begin())]);
  REQUIRE(object);
  CHECK(object->node.label == "onion");
  CHECK(object->made_by.size() == 1);
  CHECK(object->used_by.size() == 1);
}

namespace {

// Every field of a universe, in order: two universes with equal descriptions are equal.
std::string every_field(const Universe& universe) {
  std::string text;
  for (size_t i = 0; i < universe.objects.size(); ++i) {
    const ObjectNode& node = universe.objects[i];
    text += "object " + std::to_string(universe.object_ids[i]) + " " + node.label + " " + std::to_string(node.foon_id);
    for (const State& state : node.states) {
      text += " [" + state.label + " " + std::to_string(state.foon_id) + " related " + state.related;
      for (const std::string& ingredient : state.ingredients) text += " + " + ingredient;
      text += "]";
    }
    text += "\n";
  }
  auto side = [](const std::vector<UnitEdge>& edges) {
    std::string out;
    for (const UnitEdge& edge : edges) out += " " + std::to_string(edge.object) + (edge.in_motion ? "*" : "");
    return out;
  };
  for (const UniverseUnit& unit : universe.units)
    text += "unit " + std::to_string(unit.id) + " " + unit.motion + " " + std::to_string(unit.motion_foon_id) + side(unit.inputs) +
            " ->" + side(unit.outputs) + "\n";
  for (const UniverseRecipe& recipe : universe.recipes) {
    text += "recipe " + std::to_string(recipe.id) + " " + recipe.kind + " " + recipe.name + ":";
    for (size_t unit : recipe.units) text += " " + std::to_string(unit);
    for (const RecipeGoal& goal : recipe.goals) text += " goal " + std::to_string(goal.object) + " " + goal.category_tag;
    text += "\n";
  }
  return text;
}

void execute(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(path.string().c_str(), &db);
  const int code = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  sqlite3_close(db);
  REQUIRE(code == SQLITE_OK);
}

}  // namespace

TEST_CASE("the universe snapshot every write transaction rewrites reads as the tables do") {
  const auto path = test::scratch_folder("store_universe_snapshot") / "kb.db";
  auto store = Store::open(path);
  store.transaction([&] {
    store.merge(test::project_foon_recipe("gyudon"));
    store.merge(recipe_from_text("a", kCut + kFry));
  });
  CHECK(first_value(path, "SELECT COUNT(*) FROM universe_snapshot") == "1");
  const std::string from_snapshot = every_field(store.universe());
  execute(path, "DELETE FROM universe_snapshot");
  const std::string from_tables = every_field(Store::open(path).universe());
  CHECK(from_snapshot == from_tables);
  CHECK(from_tables.find("recipe 2 foon-text a: ") != std::string::npos);

  // A merge rewrites it in its own transaction: the next read sees the new recipe.
  store.merge(recipe_from_text("b", kCut + kFry + kServe));
  CHECK(first_value(path, "SELECT COUNT(*) FROM universe_snapshot") == "1");
  const std::string grown = every_field(Store::open(path).universe());
  CHECK(grown.find(" b: ") != std::string::npos);
  execute(path, "DELETE FROM universe_snapshot");
  CHECK(every_field(Store::open(path).universe()) == grown);

  // A snapshot that does not decode is not trusted: the tables are read instead.
  store.merge(recipe_from_text("c", kCut));
  const std::string with_c = every_field(Store::open(path).universe());
  execute(path, "UPDATE universe_snapshot SET data = substr(data, 1, length(data) / 2)");
  CHECK(every_field(Store::open(path).universe()) == with_c);
  execute(path, "UPDATE universe_snapshot SET data = CAST('foonkb-universe-1 and then nonsense' AS BLOB)");
  CHECK(every_field(Store::open(path).universe()) == with_c);
}

TEST_CASE("a version-3 universe is upgraded in place when opened: the same universe, version 4, snapshotted again") {
  const auto folder = test::scratch_folder("store_upgrade");
  const auto path = folder / "kb.db";
  {
    auto store = Store::open(path);
    store.transaction([&] {
      store.merge(test::project_foon_recipe("gyudon"));
      store.merge(recipe_from_text("a", kCut + kFry));
    });
  }
  const std::string universe = every_field(Store::open(path).universe());
  // What version 3 was: these tables without the snapshot.
  execute(path, "DROP TABLE universe_snapshot");
  set_user_version(path, 3);

  auto store = Store::open(path);
  CHECK(first_value(path, "PRAGMA user_version") == "4");
  CHECK(first_value(path, "SELECT COUNT(*) FROM universe_snapshot") == "0");
  CHECK(every_field(store.universe()) == universe);
  CHECK(store.merge(recipe_from_text("b", kCut + kFry + kServe)).units_new == 1);
  CHECK(first_value(path, "SELECT COUNT(*) FROM universe_snapshot") == "1");
  // Version 2 has other indexes and columns: refused, not upgraded.
  set_user_version(path, 2);
  CHECK_THROWS_WITH(Store::open(path), Catch::Contains("database schema version 2, but this foonkb reads version 4"));
}
