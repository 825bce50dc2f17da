// A failing machine and concurrent users through the foonkb binary (issue 14): kill -9 at random
// moments of a large import leaves an intact database holding the previous universe exactly (an
// import that finished first holds all of it); readers during an import see the universe before or after it, never part
// of it; two writers at once both finish, the second waiting for the first.
#include <catch2/catch.hpp>

#include <algorithm>

#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::run_foonkb;

namespace {

// A recipe of `units` distinct units: large enough that its import takes a good part of a second.
std::string large_recipe(size_t units, const std::string& prefix) {
  std::string text;
  text.reserve(units * 80);
  for (size_t i = 0; i < units; ++i) {
    const std::string n = std::to_string(i);
    text += "O1\t" + prefix + " item " + n + "\t0\nS1\tstate " + std::to_string(i % 50) + "\nM1\tmotion " +
            std::to_string(i % 20) + "\nO2\t" + prefix + " result " + n + "\t0\nS2\tdone\n//\n";
  }
  return text;
}

// Starts the binary with `arguments` in `folder`; returns its process id.
pid_t start_foonkb(const std::filesystem::path& folder, const std::vector<std::string>& arguments) {
  const pid_t child = fork();
  if (child == 0) {
    if (chdir(folder.c_str()) != 0) _exit(127);
    const std::string binary = test::foonkb_binary().string();
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return child;
}

int wait_for(pid_t child) {
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : (WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1);
}

std::string integrity_of(const std::filesystem::path& database) {
  sqlite3* db = nullptr;
  std::string result;
  if (sqlite3_open(database.c_str(), &db) == SQLITE_OK)
    sqlite3_exec(db, "PRAGMA integrity_check; PRAGMA foreign_key_check;", [](void* out, int columns, char** values, char**) {
      for (int i = 0; i < columns; ++i) *static_cast<std::string*>(out) += std::string(values[i] ? values[i] : "NULL") + ";";
      return 0;
    }, &result, nullptr);
  sqlite3_close(db);
  return result;
}

// "units: N" from foonkb stats, -1 when stats failed.
long units_in(const std::filesystem::path& folder) {
  const auto stats = run_foonkb(folder, "--db kb.db stats");
  if (stats.exit_code != 0) return -1;
  const size_t at = stats.output.find("units");
  if (at == std::string::npos) return -1;
  const size_t digits = stats.output.find_first_of("0123456789", at);
  return std::stol(stats.output.substr(digits));
}

}  // namespace

TEST_CASE("kill -9 at random moments of a large import: the database is intact with the previous universe exact") {
  const auto folder = test::scratch_folder("cli_crash_kill");
  test::write_file(folder / "small.txt", large_recipe(20, "small"));
  test::write_file(folder / "large.txt", large_recipe(60000, "large"));
  REQUIRE(run_foonkb(folder, "--db kb.db import small.txt").exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");

  // How long a whole import takes here, so that the kills fall inside one.
  const auto started = std::chrono::steady_clock::now();
  std::filesystem::copy_file(folder / "kb.db", folder / "timing.db");
  REQUIRE(run_foonkb(folder, "--db timing.db import large.txt").exit_code == 0);
  const auto whole = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started);

  // Random moments, earliest first: an import that outruns its kill (the machine's speed drifts)
  // ends the attempts, so the kills before it must be the early ones.
  std::mt19937 random(14);
  std::vector<long> delays;
  for (int attempt = 0; attempt < 7; ++attempt)
    delays.push_back(std::uniform_int_distribution<long>(5, std::max<long>(10, whole.count() * 8 / 10))(random));
  std::sort(delays.begin(), delays.end());
  int killed = 0;
  for (int attempt = 0; attempt < 7; ++attempt) {
    const auto delay = std::chrono::milliseconds(delays[attempt]);
    const pid_t child = start_foonkb(folder, {"--db", "kb.db", "import", "large.txt"});
    std::this_thread::sleep_for(delay);
    kill(child, SIGKILL);
    const int status = wait_for(child);
    killed += status == 128 + SIGKILL ? 1 : 0;
    INFO("attempt " << attempt << " killed after " << delay.count() << " ms of " << whole.count() << ", status " << status);
    CHECK(integrity_of(folder / "kb.db") == "ok;");
    CHECK((status == 0 || status == 128 + SIGKILL));
    if (test::database_dump(folder / "kb.db") == before) continue;
    // Otherwise the import committed before the kill (or finished): then all of it is there.
    CHECK(units_in(folder) == 20 + 60000);
    break;
  }
  CHECK(killed >= 1);
}

TEST_CASE("readers during an import see the universe before or after it, never part of it") {
  const auto folder = test::scratch_folder("cli_crash_readers");
  test::write_file(folder / "small.txt", large_recipe(20, "small"));
  test::write_file(folder / "large.txt", large_recipe(40000, "large"));
  REQUIRE(run_foonkb(folder, "--db kb.db import small.txt").exit_code == 0);
  const long before = units_in(folder);
  REQUIRE(before == 20);
  const pid_t writer = start_foonkb(folder, {"--db", "kb.db", "import", "large.txt"});
  std::vector<long> seen;
  for (int read = 0; read < 200; ++read) {
    int status = 0;
    if (waitpid(writer, &status, WNOHANG) == writer) {
      CHECK(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 0);
      seen.push_back(units_in(folder));
      break;
    }
    seen.push_back(units_in(folder));
  }
  if (seen.size() == 200) CHECK(wait_for(writer) == 0);
  for (long units : seen) {
    INFO("a reader saw " << units << " units");
    CHECK((units == before || units == before + 40000));
  }
  CHECK(units_in(folder) == before + 40000);
  CHECK(integrity_of(folder / "kb.db") == "ok;");
}

TEST_CASE("two writers at once: both finish, the second waiting for the first, nothing lost") {
  const auto folder = test::scratch_folder("cli_crash_two_writers");
  test::write_file(folder / "first.txt", large_recipe(30000, "first"));
  test::write_file(folder / "second.txt", large_recipe(30000, "second"));
  REQUIRE(run_foonkb(folder, "--db kb.db import " + test::write_file(folder / "small.txt", large_recipe(20, "small")).string()).exit_code == 0);
  const pid_t first = start_foonkb(folder, {"--db", "kb.db", "--wait", "120", "import", "first.txt"});
  const pid_t second = start_foonkb(folder, {"--db", "kb.db", "--wait", "120", "import", "second.txt"});
  CHECK(wait_for(first) == 0);
  CHECK(wait_for(second) == 0);
  CHECK(units_in(folder) == 20 + 60000);
  CHECK(integrity_of(folder / "kb.db") == "ok;");
  const auto recipes = run_foonkb(folder, "--db kb.db recipes");
  CHECK(contains(recipes.output, "first"));
  CHECK(contains(recipes.output, "second"));
}
