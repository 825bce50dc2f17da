// The command line as a new user meets it: --version; a mistyped command or option named with the
// closest one; --db after the command; read-only commands never create a database; a missing input
// file is exit 3 whatever the command; --json on the query commands; goals printed as tree takes
// them; a name several sources share is warned about and chosen with --kind.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/commands.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::quoted;
using test::run_foonkb;

namespace {

std::filesystem::path imported_folder(const std::string& name) {
  const auto folder = test::scratch_folder(name);
  const auto imported = run_foonkb(folder, "--db kb.db import " + quoted(test::project_recipe("peanut_butter_sandwich").string()) +
                                               " " + quoted(test::project_recipe("gyudon").string()));
  INFO(imported.output);
  REQUIRE(imported.exit_code == 0);
  return folder;
}

}  // namespace

TEST_CASE("command line: --version, the closest command or option for a typo, --db after the command") {
  const auto folder = imported_folder("cli_command_line_typos");
  const auto version = run_foonkb(folder, "--version");
  CHECK(version.exit_code == 0);
  CHECK_THAT(version.output, Catch::StartsWith("foonkb 0.1.0"));

  const auto typo = run_foonkb(folder, "imprt x.txt");
  CHECK(typo.exit_code == 1);
  CHECK(contains(typo.output, "unknown command 'imprt'; did you mean 'import'?"));
  const auto nested = run_foonkb(folder, "--db kb.db show units 42");
  CHECK(nested.exit_code == 1);
  CHECK(contains(nested.output, "unknown command 'units' of 'show'; did you mean 'unit'?"));
  const auto option = run_foonkb(folder, "--db kb.db export --frmat dot");
  CHECK(option.exit_code == 1);
  CHECK(contains(option.output, "unknown option '--frmat' for 'export'; did you mean '--format'?"));

  const auto after = run_foonkb(folder, "stats --db kb.db");
  INFO(after.output);
  CHECK(after.exit_code == 0);
  CHECK(contains(after.output, "recipes         2\n"));
  CHECK(run_foonkb(folder, "show recipe gyudon --db kb.db").exit_code == 0);
}

TEST_CASE("command line: read-only commands never create a database, and a missing input file is exit 3 for every command") {
  const auto folder = test::scratch_folder("cli_command_line_missing");
  for (const char* command : {"stats", "recipes", "plans", "search bread", "show unit 1", "show recipe x", "tree --goal sandwich",
                              "export --format dot"}) {
    const auto result = run_foonkb(folder, std::string("--db nothing.db ") + command);
    INFO(command << ": " << result.output);
    CHECK(result.exit_code == 3);
    CHECK(contains(result.output, "nothing.db"));
  }
  CHECK_FALSE(std::filesystem::exists(folder / "nothing.db"));

  const std::string env = quoted(test::environment_file().string());
  const std::vector<std::string> commands{"import missing.txt", "export --format foon --tree missing.json",
                                         "validate --env missing.json --plan missing.txt", "validate --env " + env + " --plan missing.txt",
                                         "motion --env missing.json --plan missing.txt", "robot --urdf out.urdf --robot missing.json"};
  for (const std::string& command : commands) {
    const auto result = run_foonkb(folder, "--db kb.db " + command);
    INFO(command << ": " << result.output);
    CHECK(result.exit_code == 3);
    CHECK(contains(result.output, "missing."));
  }
}

TEST_CASE("command line: --json on stats, recipes, search, show and tree, and recipes names goals as tree takes them") {
  const auto folder = imported_folder("cli_command_line_json");
  auto json_of = [&](const std::string& command) {
    const auto result = run_foonkb(folder, "--db kb.db " + command);
    INFO(command << ": " << result.output);
    REQUIRE(result.exit_code == 0);
    return nlohmann::json::parse(result.output);
  };
  CHECK(json_of("stats --json")["recipes"] == 2);
  const nlohmann::json recipes = json_of("recipes --json");
  REQUIRE(recipes.size() == 2);
  const auto sandwich = std::find_if(recipes.begin(), recipes.end(), [](const auto& r) { return r["name"] == "peanut_butter_sandwich"; });
  REQUIRE(sandwich != recipes.end());
  CHECK((*sandwich)["goals"][0] == nlohmann::json({{"label", "sandwich"}, {"states", {"contains{peanut butter}", "on[plate]"}}}));
  CHECK(json_of("search --json bread").size() > 0);
  const nlohmann::json unit = json_of("show --json unit 1");
  CHECK(unit["outputs"].size() > 0);
  CHECK(unit["occurrences"][0]["position"] == 1);
  CHECK(json_of("show recipe peanut_butter_sandwich --json")["units"].size() == 3);
  CHECK(json_of("show object 3 --json")["id"] == 3);

  const auto text = run_foonkb(folder, "--db kb.db recipes");
  const std::string goal = "--goal sandwich --state 'contains{peanut butter}' --state 'on[plate]'";
  CHECK(contains(text.output, "peanut_butter_sandwich\tfoon-text\t3 units\tgoal " + goal + "\n"));
  const nlohmann::json tree = json_of("tree --json " + goal);
  CHECK(tree["makes"]["label"] == "sandwich");
  CHECK(tree["steps"].size() == 3);
}

TEST_CASE("command line: a recipe name several sources share is warned about and chosen with --kind") {
  const auto folder = imported_folder("cli_command_line_kinds");
  const auto json_file = folder / "peanut_butter_sandwich.json";
  REQUIRE(run_foonkb(folder, "--db kb.db export --format json --recipe peanut_butter_sandwich --out " + quoted(json_file.string())).exit_code == 0);
  REQUIRE(run_foonkb(folder, "--db kb.db import " + quoted(json_file.string())).exit_code == 0);
  const auto newest = run_foonkb(folder, "--db kb.db show recipe peanut_butter_sandwich");
  CHECK(newest.exit_code == 0);
  CHECK(contains(newest.output, "2 sources are named 'peanut_butter_sandwich' (foon-text, foon-json); this is the newest, of kind foon-json (choose one with --kind)"));
  const auto chosen = run_foonkb(folder, "--db kb.db show recipe peanut_butter_sandwich --kind foon-text");
  CHECK(chosen.exit_code == 0);
  CHECK_FALSE(contains(chosen.output, "sources are named"));
  CHECK(contains(chosen.output, "(foon-text,"));
  const auto exported = run_foonkb(folder, "--db kb.db export --format foon --recipe peanut_butter_sandwich --kind foon-text");
  CHECK(exported.exit_code == 0);
  CHECK(run_foonkb(folder, "--db kb.db show recipe peanut_butter_sandwich --kind video").exit_code == 3);
}
