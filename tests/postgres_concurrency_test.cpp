// Many processes on one PostgreSQL universe, through the foonkb binary: concurrent imports give
// exactly what importing their inputs one after another gives; a process killed mid-merge leaves
// nothing of its work; readers see whole merges only; `db copy` moves a universe exactly.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

#include "importers/foon_text.h"
#include "src/store/store.h"
#include "tests/postgres/universe_description.h"
#include "tests/support/commands.h"
#include "tests/support/corpus.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/postgres.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::quoted;

namespace {

std::string words(const std::vector<std::filesystem::path>& files) {
  std::string text;
  for (const auto& file : files) text += " " + quoted(file.string());
  return text;
}

// The shell command that imports `files` into `database`, its output and exit code into `log`.
std::string import_command(const std::string& database, const std::vector<std::filesystem::path>& files,
                           const std::filesystem::path& log) {
  return "FOONKB_DB=" + quoted(database) + " " + quoted(test::foonkb_binary().string()) + " import --quiet" + words(files) +
         " >" + quoted(log.string()) + " 2>&1; echo $? >>" + quoted(log.string());
}

// Waits until the log import_command writes ends with the exit code (at most a minute); returns it.
int exit_code_in(const std::filesystem::path& log) {
  for (int tenth = 0; tenth < 600; ++tenth) {
    if (std::filesystem::exists(log)) {
      std::string text = test::read_file(log);
      if (text.size() > 1 && text.back() == '\n') {
        text.pop_back();
        const std::string last = text.substr(text.rfind('\n') + 1);
        if (!last.empty() && std::all_of(last.begin(), last.end(), [](char c) { return c >= '0' && c <= '9'; }))
          return std::stoi(last);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return -1;
}

}  // namespace

TEST_CASE("four processes importing into one PostgreSQL universe at once give the universe of their imports one after another") {
  const auto files = test::corpus_files(test::corpus_folder());
  const auto folder = test::scratch_folder("postgres_concurrent_import");
  const std::string url = test::fresh_postgres_database("concurrent_import");
  // Each worker a share of the corpus and the same ten shared files: those are merged once, by whichever commits first.
  constexpr size_t kWorkers = 4;
  std::vector<std::vector<std::filesystem::path>> shares(kWorkers);
  for (size_t i = 10; i < files.size(); ++i) shares[i % kWorkers].push_back(files[i]);
  for (auto& share : shares) share.insert(share.end(), files.begin(), files.begin() + 10);
  std::string all_at_once;
  for (size_t w = 0; w < kWorkers; ++w)
    all_at_once += "(" + import_command(url, shares[w], folder / ("worker" + std::to_string(w) + ".log")) + ") & ";
  test::run_shell(all_at_once + "wait");
  for (size_t w = 0; w < kWorkers; ++w) {
    const std::string log = test::run_shell("cat " + quoted((folder / ("worker" + std::to_string(w) + ".log")).string())).output;
    CHECK_THAT(log, Catch::EndsWith("\n0\n"));
  }

  // The order the workers committed in: the order of their first own (not shared) file's source.
  Store concurrent = Store::open(url);
  std::map<int64_t, size_t> order;  // source id -> worker
  for (const SourceRecord& record : concurrent.sources())
    for (size_t w = 0; w < kWorkers; ++w)
      if (record.source.path == shares[w].front().string()) order.emplace(record.id, w);
  REQUIRE(order.size() == kWorkers);
  const auto sequential_path = folder / "sequential.db";
  for (const auto& [source_id, worker] : order) {
    const test::CommandResult result = test::run_shell(import_command(sequential_path.string(), shares[worker], folder / "sequential.log") +
                                                       "; cat " + quoted((folder / "sequential.log").string()));
    CHECK_THAT(result.output, Catch::EndsWith("\n0\n"));
  }
  Store sequential = Store::open(sequential_path);
  CHECK(sequential.stats().recipes == files.size());
  CHECK(test::description(concurrent) == test::description(sequential));
}

TEST_CASE("an import killed mid-merge leaves the PostgreSQL universe as it was, and readers meanwhile see whole merges only") {
  const auto files = test::corpus_files(test::corpus_folder());
  const auto folder = test::scratch_folder("postgres_killed_import");
  const std::string url = test::fresh_postgres_database("killed_import");
  const std::vector<std::filesystem::path> first(files.begin(), files.begin() + 5), rest(files.begin() + 5, files.end());
  REQUIRE(test::run_shell(import_command(url, first, folder / "first.log")).exit_code == 0);
  Store store = Store::open(url);
  const std::string before = test::description(store);
  const size_t units_before = store.stats().occurrences;

  for (const char* delay : {"0.05", "0.1", "0.2", "0.4"}) {
    test::run_shell("FOONKB_DB=" + quoted(url) + " " + quoted(test::foonkb_binary().string()) + " import --quiet" + words(rest) +
                    " >/dev/null 2>&1 & sleep " + delay + "; kill -9 $! 2>/dev/null; wait");
    const std::string after = test::description(store);
    if (after != before) {  // it committed before the kill: then all of it is there
      CHECK(store.stats().recipes == files.size());
      break;
    }
    CHECK(store.stats().occurrences == units_before);
  }

  // A writer and a reader at once: every universe the reader loads is whole (its occurrences name
  // units and objects of the same snapshot) and holds the first files or all of them.
  const std::string second = test::fresh_postgres_database("killed_import_reader");
  REQUIRE(test::run_shell(import_command(second, first, folder / "second.log")).exit_code == 0);
  Store reader = Store::open(second);
  const size_t recipes_before = reader.universe().recipes.size();
  test::run_shell("(" + import_command(second, rest, folder / "writer.log") + ") >/dev/null 2>&1 &");
  size_t loads = 0, whole = 0;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const Universe universe = reader.universe();
    ++loads;
    bool consistent = universe.recipes.size() == recipes_before || universe.recipes.size() == files.size();
    for (const UniverseRecipe& recipe : universe.recipes)
      for (size_t unit : recipe.units) consistent = consistent && unit < universe.units.size();
    for (const UniverseUnit& unit : universe.units)
      for (const auto* side : {&unit.inputs, &unit.outputs})
        for (const UnitEdge& edge : *side) consistent = consistent && edge.object < universe.objects.size();
    whole += consistent;
    if (universe.recipes.size() == files.size()) break;
  }
  CHECK(whole == loads);
  CHECK(exit_code_in(folder / "writer.log") == 0);
  CHECK(reader.universe().recipes.size() == files.size());
}

TEST_CASE("db copy moves a universe between SQLite and PostgreSQL exactly, both ways") {
  const auto files = test::corpus_files(test::corpus_folder());
  const auto folder = test::scratch_folder("postgres_db_copy");
  const auto original = folder / "original.db";
  REQUIRE(test::run_shell(import_command(original.string(), files, folder / "import.log")).exit_code == 0);
  const std::string url = test::fresh_postgres_database("db_copy");
  const auto back = folder / "back.db";
  const auto copy = [&](const std::string& from, const std::string& to) {
    return test::run_shell(quoted(test::foonkb_binary().string()) + " db copy --from " + quoted(from) + " --to " + quoted(to));
  };
  const test::CommandResult there = copy(original.string(), url);
  CHECK(there.exit_code == 0);
  CHECK_THAT(there.output, Catch::Contains("100 recipes"));
  const test::CommandResult again = copy(original.string(), url);
  CHECK(again.exit_code == 2);  // into a universe that is not empty: refused, nothing changed
  CHECK_THAT(again.output, Catch::Contains("not empty"));
  CHECK(copy(url, back.string()).exit_code == 0);
  CHECK(test::database_dump(back) == test::database_dump(original));  // every row, id and time
  {
    Store sqlite = Store::open(original);
    Store postgresql = Store::open(url);
    CHECK(test::description(postgresql) == test::description(sqlite));
  }
  // The copied PostgreSQL universe goes on growing: new rows get new ids.
  const std::string extra = "O1\tegg\t0\nS2\twhole\nM3\tcrack\nO1\tegg\t0\nS4\tcracked\n//\n";
  const auto recipe_file = test::write_file(folder / "egg.txt", extra);
  CHECK(test::run_shell(import_command(url, {recipe_file}, folder / "egg.log")).exit_code == 0);
  CHECK(Store::open(url).stats().recipes == files.size() + 1);
}
