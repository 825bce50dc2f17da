// Every command on PostgreSQL prints what it prints on SQLite: the README's example session
// (import, tree, plan, plans, motion from a stored plan, stats) runs with FOONKB_DB naming a
// PostgreSQL database and prints what the README shows, and ingest of the sample video and the
// reading commands after it (recipes, show, search, export) print on both backends the same, row
// ids included.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/commands.h"
#include "tests/support/postgres.h"
#include "tests/support/project_files.h"
#include "tests/support/readme_session.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// The session's /tmp/ files in `folder` instead, so that runs at once do not share them.
std::string in_folder(const std::string& text, const std::filesystem::path& folder) {
  return std::regex_replace(text, std::regex("/tmp/"), folder.string() + "/");
}

// Runs `command` from the repository root as the README's session does, with FOONKB_DB=`database`.
CommandResult run_in_session(const std::string& database, const std::string& command) {
  const std::string environment = "cd " + quoted(source_file("").string()) + " && PATH=" +
                                  quoted(foonkb_binary().parent_path().string()) + ":\"$PATH\" FOONKB_DB=" + quoted(database) + " ";
  return run_shell(environment + "sh -c " + quoted(command) + " 2>&1");
}

}  // namespace

TEST_CASE("every command prints on PostgreSQL what it prints on SQLite: the README's session, ingest, recipes, show, search, export") {
  const std::filesystem::path sqlite_folder = scratch_folder("postgres_commands/sqlite");
  const std::filesystem::path postgres_folder = scratch_folder("postgres_commands/postgresql");
  const std::string sqlite = (sqlite_folder / "kb.db").string();
  const std::string postgresql = fresh_postgres_database("commands");
  const std::vector<ExampleCommand> session = readme_session();
  REQUIRE(session.size() > 3);
  for (const ExampleCommand& example : session) {
    REQUIRE(run_in_session(sqlite, in_folder(example.command, sqlite_folder)).exit_code == 0);
    const CommandResult result = run_in_session(postgresql, in_folder(example.command, postgres_folder));
    INFO("$ " << example.command << " (PostgreSQL)\n" << result.output);
    REQUIRE(result.exit_code == 0);
    std::vector<std::string> expected;
    for (const std::string& line : example.expected) expected.push_back(in_folder(line, postgres_folder));
    check_output(expected, lines_of(result.output));
  }
  // ingest first: the readers after it see the video's source too. Each backend's files in its
  // folder; the outputs compared with the folder as /tmp/ and the database as <db>.
  for (const char* command :
       {"foonkb ingest data/samples/gyudon.mp4 --subtitles data/samples/gyudon.srt --env data/environments/dual_ur3e.json"
        " --work /tmp/gyudon.work",
        "foonkb recipes", "foonkb recipes --json", "foonkb show recipe peanut_butter_sandwich", "foonkb show recipe gyudon --kind video",
        "foonkb show unit 14", "foonkb show object 20 --json", "foonkb search onion", "foonkb export --format foon",
        "foonkb export --format json --recipe beef_stir_fry --kind plan", "foonkb export --format dot --recipe miso_soup",
        "foonkb stats --json"}) {
    const auto run = [&](const std::string& database, const std::filesystem::path& folder) {
      CommandResult result = run_in_session(database, in_folder(command, folder));
      for (size_t at; (at = result.output.find(database)) != std::string::npos;) result.output.replace(at, database.size(), "<db>");
      result.output = std::regex_replace(result.output, std::regex(folder.string() + "/"), "/tmp/");
      return result;
    };
    const CommandResult on_sqlite = run(sqlite, sqlite_folder);
    const CommandResult on_postgresql = run(postgresql, postgres_folder);
    INFO("$ " << command << "\nSQLite:\n" << on_sqlite.output << "\nPostgreSQL:\n" << on_postgresql.output);
    REQUIRE(on_sqlite.exit_code == 0);
    CHECK(on_postgresql.exit_code == 0);
    check_output(lines_of(on_sqlite.output), lines_of(on_postgresql.output));
  }
}
