// Failure injection into every write path of `foonkb cook` (issue 14): the script's folder missing,
// its text form blocked, a full disk (a tmpfs of one page, filled), a read-only file system (a tmpfs
// mounted read-only) and the database busy past --wait. Each run fails with its exit code and the
// file or the database in the message, and leaves the database (its whole dump) and the folder
// (every file's name and bytes) exactly as they were. The mounts need root; without it those two
// cases are skipped, saying so.
#include <catch2/catch.hpp>

#include <sqlite3.h>
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/skip.h"

using namespace foonkb;
using test::contains;
using test::quoted;
using test::run_foonkb;

namespace {

// Water poured from its measuring cup into a pot: one robot unit (the pot starts empty).
constexpr const char* kWaterPot =
    "O4\tmeasuring cup\t1\nS6\tcontains\t{water}\nO5\twater\t0\nS5\tin\t[measuring cup]\nO6\tpot\t0\nS3\tempty\n"
    "M2\tpour\t0:06\t0:08\n"
    "O6\tpot\t0\nS6\tcontains\t{water}\nO5\twater\t0\nS5\tin\t[pot]\n//\n";

// Every file under `folder` with its bytes: what a failed run must not change.
std::map<std::string, std::string> listing(const std::filesystem::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    files[std::filesystem::relative(entry.path(), folder).string()] =
        entry.is_regular_file() ? test::read_file(entry.path()) : std::string("(folder)");
  return files;
}

// A folder with the recipe imported and a kitchen for the pot generated, as a user prepares a cook.
struct Kitchen {
  std::filesystem::path folder, database, environment;
  std::string cook(const std::string& out) const {
    return "--db " + quoted(database.string()) + " cook --goal pot --state 'contains{water}' --env " +
           quoted(environment.string()) + " --out " + quoted(out);
  }
};

Kitchen prepared(const std::string& name) {
  Kitchen kitchen;
  kitchen.folder = test::scratch_folder("pipeline_cook_failure/" + name);
  kitchen.database = kitchen.folder / "kb.db";
  kitchen.environment = kitchen.folder / "kitchen.json";
  test::write_file(kitchen.folder / "water_pot.txt", kWaterPot);
  REQUIRE(run_foonkb(kitchen.folder, "--db kb.db import water_pot.txt").exit_code == 0);
  const auto generated = run_foonkb(kitchen.folder, "--db kb.db kitchen --goal pot --state 'contains{water}' --out kitchen.json");
  INFO(generated.output);
  REQUIRE(generated.exit_code == 0);
  return kitchen;
}

// Runs the cook into `out` and checks that it fails with `exit_code`, naming `named`, and that the
// database and the folders `watched` are as they were.
void check_failed_cook(const Kitchen& kitchen, const std::string& out, int exit_code, const std::string& named,
                       const std::vector<std::filesystem::path>& watched) {
  const std::string database_before = test::database_dump(kitchen.database);
  std::vector<std::map<std::string, std::string>> before;
  for (const auto& folder : watched) before.push_back(listing(folder));
  const auto result = run_foonkb(kitchen.folder, kitchen.cook(out));
  INFO(result.output);
  CHECK(result.exit_code == exit_code);
  CHECK(contains(result.output, named));
  CHECK(test::database_dump(kitchen.database) == database_before);
  for (size_t i = 0; i < watched.size(); ++i) CHECK(listing(watched[i]) == before[i]);
}

// A tmpfs of one page at `mount_point` for the length of a test; nullopt-like `mounted` false
// when this process may not mount (no root).
struct TinyFileSystem {
  std::filesystem::path mount_point;
  bool mounted = false;
  explicit TinyFileSystem(std::filesystem::path at) : mount_point(std::move(at)) {
    std::filesystem::create_directories(mount_point);
    mounted = geteuid() == 0 && ::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=4k") == 0;
  }
  void make_read_only() const {
    REQUIRE(::mount("tmpfs", mount_point.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=4k") == 0);
  }
  ~TinyFileSystem() {
    if (mounted) ::umount(mount_point.c_str());
  }
  TinyFileSystem(const TinyFileSystem&) = delete;
  TinyFileSystem& operator=(const TinyFileSystem&) = delete;
};

}  // namespace

TEST_CASE("cook: the cook this file breaks succeeds when nothing is broken") {
  const Kitchen kitchen = prepared("works");
  const std::string before = test::database_dump(kitchen.database);
  const auto result = run_foonkb(kitchen.folder, kitchen.cook("script.json"));
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  CHECK(std::filesystem::exists(kitchen.folder / "script.json"));
  CHECK(std::filesystem::exists(kitchen.folder / "script.txt"));
  CHECK(test::database_dump(kitchen.database) != before);  // the script merged as a plan source
}

TEST_CASE("cook: a script folder that does not exist fails with nothing merged and nothing written") {
  const Kitchen kitchen = prepared("missing_folder");
  check_failed_cook(kitchen, "nowhere/script.json", 4, "nowhere/script.json", {kitchen.folder});
  CHECK_FALSE(std::filesystem::exists(kitchen.folder / "nowhere"));
}

TEST_CASE("cook: the text form blocked by a folder of its name leaves no JSON form behind") {
  const Kitchen kitchen = prepared("blocked_text");
  std::filesystem::create_directory(kitchen.folder / "script.txt");
  check_failed_cook(kitchen, "script.json", 4, "script.txt", {kitchen.folder});
  CHECK_FALSE(std::filesystem::exists(kitchen.folder / "script.json"));
}

TEST_CASE("cook: a full disk under the script fails with nothing merged and no part of a file left") {
  const Kitchen kitchen = prepared("full_disk");
  const TinyFileSystem disk(kitchen.folder / "disk");
  if (!disk.mounted) test::skip_test("mounting a tmpfs needs root");
  // The one page taken, so that the script's first bytes find no room.
  std::filesystem::path filler = disk.mount_point / "filler";
  test::write_file(filler, std::string(4096, 'x'));
  check_failed_cook(kitchen, (disk.mount_point / "script.json").string(), 4, "script.json",
                    {kitchen.folder, disk.mount_point});
}

TEST_CASE("cook: a read-only file system under the script fails with nothing merged") {
  const Kitchen kitchen = prepared("read_only");
  const TinyFileSystem disk(kitchen.folder / "disk");
  if (!disk.mounted) test::skip_test("mounting a tmpfs needs root");
  disk.make_read_only();
  check_failed_cook(kitchen, (disk.mount_point / "script.json").string(), 4, "script.json",
                    {kitchen.folder, disk.mount_point});
}

TEST_CASE("cook: a database another process keeps busy past --wait fails with the script files not left") {
  const Kitchen kitchen = prepared("busy");
  sqlite3* writer = nullptr;
  REQUIRE(sqlite3_open(kitchen.database.c_str(), &writer) == SQLITE_OK);
  const std::string database_before = test::database_dump(kitchen.database);
  const auto folder_before = listing(kitchen.folder);
  // The test holds the write lock as a long import would.
  REQUIRE(sqlite3_exec(writer, "BEGIN IMMEDIATE;", nullptr, nullptr, nullptr) == SQLITE_OK);
  const auto result = run_foonkb(kitchen.folder, "--wait 1 " + kitchen.cook("script.json"));
  sqlite3_exec(writer, "ROLLBACK;", nullptr, nullptr, nullptr);
  sqlite3_close(writer);
  INFO(result.output);
  CHECK(result.exit_code == 4);
  CHECK(contains(result.output, "stayed busy"));
  CHECK(test::database_dump(kitchen.database) == database_before);
  CHECK(listing(kitchen.folder) == folder_before);
}
