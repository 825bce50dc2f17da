// End to end through the foonkb binary: import, stats, recipes, show, search; exit codes, and a
// database left exactly as it was by a failing command.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <filesystem>

#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::run_foonkb;

namespace {

const std::string kGood =
    "O1\tonion\t0\nS2\twhole\nO3\tknife\t1\nM4\tcut\t0:01\t0:05\nO1\tonion\t0\nS5\tsliced\n//\n";
// Line 3: an unbalanced bracket; the second unit is fine.
const std::string kBad = "O1\tbowl\t0\nS2\tcontains\t{egg\nM3\tmix\nO1\tbowl\t0\n//\n" + kGood;

std::string project_recipes() {
  std::string files;
  // Appended piece by piece: GCC 12 at -O3 reports a false -Wstringop-overflow on "'" + std::string&&.
  for (const char* name : {"gyudon", "miso_soup", "peanut_butter_sandwich", "scrambled_eggs"}) {
    files += '\'';
    files += test::project_recipe(name).string();
    files += "' ";
  }
  return files;
}

}  // namespace

TEST_CASE("import prints per-file and total counts, a second import adds nothing") {
  const auto folder = test::scratch_folder("cli_import");
  auto first = run_foonkb(folder, "import " + project_recipes());
  INFO(first.output);
  CHECK(first.exit_code == 0);
  CHECK(contains(first.output, "gyudon: 9 units, 9 new units, 30 new objects, 0 warnings, 0 skipped\n"));
  CHECK(contains(first.output, "total: 4 files, 20 units, 20 new units, 56 new objects, 0 warnings, 0 skipped\n"));
  CHECK(std::filesystem::exists(folder / "foonkb.db"));  // the default database
  auto second = run_foonkb(folder, "import " + project_recipes());
  CHECK(second.exit_code == 0);
  CHECK(contains(second.output, "gyudon: already imported (9 units), nothing added"));
  CHECK(contains(second.output, "total: 4 files, 20 units, 0 new units, 0 new objects"));
  auto quiet = run_foonkb(folder, "import --quiet " + project_recipes());
  CHECK(quiet.output == "total: 4 files, 20 units, 0 new units, 0 new objects, 0 warnings, 0 skipped\n");
}

TEST_CASE("a bad file fails the whole import and leaves the database unchanged") {
  const auto folder = test::scratch_folder("cli_import_bad");
  test::write_file(folder / "good.txt", kGood);
  test::write_file(folder / "bad.txt", kBad);
  REQUIRE(run_foonkb(folder, "--db kb.db import " + project_recipes()).exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");
  auto failed = run_foonkb(folder, "--db kb.db import good.txt bad.txt");
  INFO(failed.output);
  CHECK(failed.exit_code == 2);
  CHECK(contains(failed.output, "foonkb: bad.txt:2: unbalanced brackets: '{' without '}'; nothing was imported"));
  CHECK(test::database_dump(folder / "kb.db") == before);

  // Every structural error: file:line in the message, exit 2, nothing written.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"S1\tsliced\n", "state.txt:1: state line before any object line"},
      {"O1\tbread\t0\n//\n", "nomotion.txt:1: a unit without a motion line"},
      {"O1\ta\t0\nM2\tcut\nM3\tcut\nO1\ta\t0\n//\n", "twomotions.txt:3: a second motion line"},
      {"Q1\tx\n", "kind.txt:1: unknown line kind"},
      {"O1\tbr\xff\t0\n", "utf8.txt:1: the file is not UTF-8"},
  };
  for (const auto& [text, message] : cases) {
    const std::string file = message.substr(0, message.find(':'));
    test::write_file(folder / file, text);
    auto result = run_foonkb(folder, "--db kb.db import good.txt " + file);
    INFO(result.output);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.output, message));
    CHECK(test::database_dump(folder / "kb.db") == before);
  }
}

TEST_CASE("import --keep-going commits the good files and reports each bad one, --skip-bad-units imports the rest") {
  const auto folder = test::scratch_folder("cli_import_keep_going");
  test::write_file(folder / "good.txt", kGood);
  test::write_file(folder / "bad.txt", kBad);
  test::write_file(folder / "worse.txt", "Z\n");
  auto result = run_foonkb(folder, "--db kb.db import --keep-going bad.txt good.txt worse.txt");
  INFO(result.output);
  CHECK(result.exit_code == 2);
  CHECK(contains(result.output, "foonkb: bad.txt:2: unbalanced brackets: '{' without '}' (file not imported)"));
  CHECK(contains(result.output, "foonkb: worse.txt:1: unknown line kind"));
  CHECK(contains(result.output, "good: 1 unit, 1 new unit"));
  CHECK(contains(result.output, "2 files of 3 not imported"));
  auto stats = run_foonkb(folder, "--db kb.db stats");
  CHECK(contains(stats.output, "recipes         1\n"));

  auto skipping = run_foonkb(folder, "--db kb.db import --skip-bad-units bad.txt");
  INFO(skipping.output);
  CHECK(skipping.exit_code == 0);
  CHECK(contains(skipping.output, "bad: 1 unit, 0 new units, 0 new objects, 0 warnings, 1 skipped"));
  CHECK(contains(skipping.output, "  skipped unit bad.txt:2: unbalanced brackets"));
}

TEST_CASE("import --warnings prints each warning") {
  const auto folder = test::scratch_folder("cli_import_warnings");
  test::write_file(folder / "times.txt", "O1\ta\t0\nM2\tcut\t3:0s7\t3:17\nO1\ta\t0\nS3\tcut\n//\n");
  auto result = run_foonkb(folder, "--db kb.db import --warnings times.txt");
  CHECK(result.exit_code == 0);
  CHECK(contains(result.output, "times: 1 unit, 1 new unit, 2 new objects, 1 warning, 0 skipped"));
  CHECK(contains(result.output, "  warning: times.txt:2: malformed time '3:0s7' kept as text, without seconds"));
}

TEST_CASE("stats, recipes, show and search, not found is exit 3") {
  const auto folder = test::scratch_folder("cli_kb_reads");
  REQUIRE(run_foonkb(folder, "--db kb.db import " + project_recipes()).exit_code == 0);
  auto stats = run_foonkb(folder, "--db kb.db stats --top 2");
  CHECK(stats.exit_code == 0);
  CHECK(contains(stats.output, "recipes         4\nunits           20\noccurrences     20\nobject nodes    56\n"));
  CHECK(contains(stats.output, "most used objects (units):\n       6  frying pan\n"));
  auto recipes = run_foonkb(folder, "--db kb.db recipes");
  CHECK(contains(recipes.output, "peanut_butter_sandwich\tfoon-text\t3 units\tgoal --goal sandwich --state 'contains{peanut butter}' --state 'on[plate]'\n"));
  auto recipe = run_foonkb(folder, "--db kb.db show recipe peanut_butter_sandwich");
  CHECK(recipe.exit_code == 0);
  CHECK(contains(recipe.output, "#2, line 13, 0:06 - 0:15: spread\n"));
  CHECK(contains(recipe.output, "  out   sandwich: contains{peanut butter}, on[plate]   (goal, category 4)\n"));
  auto unit = run_foonkb(folder, "--db kb.db show unit 1");
  CHECK(unit.exit_code == 0);
  CHECK(contains(unit.output, "unit 1: cut\n"));
  CHECK(contains(unit.output, "  in  * knife: clean\n"));
  CHECK(contains(unit.output, "occurs in gyudon #1, line 2, 0:16 - 0:22"));
  auto object = run_foonkb(folder, "--db kb.db show object 3");
  CHECK(object.exit_code == 0);
  CHECK(contains(object.output, "object 3: knife: clean\n"));
  auto search = run_foonkb(folder, "--db kb.db search 'Peanut butter'");
  CHECK(search.exit_code == 0);
  CHECK(contains(search.output, "recipe\t3\tpeanut_butter_sandwich\t3 units\n"));
  CHECK(contains(search.output, "object\t"));

  CHECK(run_foonkb(folder, "--db kb.db show unit 999").exit_code == 3);
  CHECK(run_foonkb(folder, "--db kb.db show object 999").exit_code == 3);
  auto missing = run_foonkb(folder, "--db kb.db show recipe nothing");
  CHECK(missing.exit_code == 3);
  CHECK(contains(missing.output, "no recipe named 'nothing'"));
  CHECK(run_foonkb(folder, "--db kb.db search zzzz").exit_code == 3);
  CHECK(run_foonkb(folder, "--db kb.db show unit x").exit_code == 1);  // usage
  for (const char* command : {"import", "stats", "recipes", "show", "search"})
    CHECK(run_foonkb(folder, std::string(command) + " --help").exit_code == 0);
  // FOONKB_DB names the database when --db does not; without either it is ./foonkb.db, which a
  // command that only reads never creates.
  CHECK(contains(run_foonkb(folder, "recipes", "kb.db").output, "peanut_butter_sandwich\t"));
  const auto none = run_foonkb(folder, "stats");
  CHECK(none.exit_code == 3);
  CHECK(contains(none.output, "foonkb.db: no knowledge base here"));
  CHECK_FALSE(std::filesystem::exists(folder / "foonkb.db"));
}

TEST_CASE("a database of another schema version is refused with exit 2") {
  const auto folder = test::scratch_folder("cli_kb_version");
  REQUIRE(run_foonkb(folder, "--db kb.db import '" + test::project_recipe("peanut_butter_sandwich").string() + "'").exit_code == 0);
  sqlite3* db = nullptr;
  sqlite3_open((folder / "kb.db").string().c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version = 7", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  auto result = run_foonkb(folder, "--db kb.db stats");
  CHECK(result.exit_code == 2);
  CHECK(contains(result.output, "kb.db: database schema version 7, but this foonkb reads version 4"));
  CHECK(run_foonkb(folder, "--db kb.db import '" + test::project_recipe("gyudon").string() + "'").exit_code == 2);
}
