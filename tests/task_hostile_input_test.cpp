// Hostile input to the planner's commands through the foonkb binary (issue 14): an empty plan is no
// plan; numbers past the range and nesting past the depth in --env, --targets and --library are
// refused with the file and JSON path; a 50,000-character variable name in a motion library is
// refused by its schema's pattern without overflowing the stack; plan --out into a folder that does
// not exist fails with the database and every file as they were.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::run_foonkb;

namespace {

const std::string kKitchen = test::environment_file().string();
const std::string kTargets = test::targets_file("tomato_salad").string();
const std::string kLibrary = test::data_file("motion_library.json").string();

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("validate refuses an empty, blank or CR-only plan instead of saying it holds") {
  const auto folder = test::scratch_folder("task_hostile_empty_plan");
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"empty.txt", ""}, {"blank.txt", "  \n\t\n"}, {"comments.txt", "# recipe: x\n"}, {"cr_only.txt", "\r\r\r"},
           {"empty.json", R"({"recipe": "x", "steps": []})"}}) {
    test::write_file(folder / name, text);
    const auto result = run_foonkb(folder, "validate --env '" + kKitchen + "' --plan " + name);
    INFO(name << ": " << result.output);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.output, name + ":"));
    CHECK_FALSE(contains(result.output, "plan holds"));
  }
}

TEST_CASE("numbers past the range and nesting past the depth in the planner's inputs: exit 2, file and JSON path") {
  const auto folder = test::scratch_folder("task_hostile_numbers");
  const std::string kitchen = test::read_file(kKitchen);
  for (const auto& [number, message] : std::vector<std::pair<std::string, std::string>>{
           {"1e400", "not a finite number: number overflow parsing '1e400'"}, {"1e308", "the number 1e+308 is outside the range of +-1e15"}}) {
    test::write_file(folder / "kitchen.json", replaced(kitchen, "\"center\": [-0.48", "\"center\": [" + number));
    const auto result = run_foonkb(folder, "plan --no-merge --env kitchen.json --targets '" + kTargets + "' --out plan.json");
    INFO(result.output);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.output, "kitchen.json: /regions/0/center/0: JSON value refused: " + message));
  }

  test::write_file(folder / "deep.json", std::string(100000, '[') + std::string(100000, ']'));
  const auto deep = run_foonkb(folder, "plan --no-merge --env deep.json --targets '" + kTargets + "' --out plan.json");
  INFO(deep.output);
  CHECK(deep.exit_code == 2);
  CHECK(contains(deep.output, "deep.json: /0/0/0/0"));
  CHECK(contains(deep.output, "nested deeper than the limit of 64"));
}

TEST_CASE("a motion library variable of 50,000 characters is refused by the schema's pattern, no crash") {
  const auto folder = test::scratch_folder("task_hostile_long_variable");
  const std::string library = test::read_file(kLibrary);
  const std::string name = "\"name\": \"?";
  const size_t variable = library.find(name);
  REQUIRE(variable != std::string::npos);
  // "?a...aobject!" breaks ^\?[A-Za-z_][A-Za-z0-9_]*$ only at its last character: the matcher walks all of it.
  test::write_file(folder / "library.json", std::string(library).insert(variable + name.size(), std::string(50000, 'a')).insert(
                                                variable + name.size() + 50000 + 6, "!"));
  const auto result = run_foonkb(folder, "plan --no-merge --library library.json --env '" + kKitchen + "' --targets '" +
                                             kTargets + "' --out plan.json");
  INFO(result.output.substr(0, 2000));
  CHECK(result.exit_code == 2);
  CHECK(contains(result.output, "library.json: /"));
  CHECK(contains(result.output, "does not match the pattern"));
}

TEST_CASE("plan --out into a folder that does not exist leaves the database and the files as they were") {
  const auto folder = test::scratch_folder("task_hostile_plan_out");
  REQUIRE(run_foonkb(folder, "--db kb.db plan --env '" + kKitchen + "' --targets '" + kTargets + "' --out first.json").exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");
  const auto missing = run_foonkb(folder, "--db kb.db plan --env '" + kKitchen + "' --targets '" +
                                              test::targets_file("onion_salad").string() + "' --out nowhere/plan.json");
  INFO(missing.output);
  CHECK(missing.exit_code == 4);
  CHECK(contains(missing.output, "nowhere/plan.json"));
  CHECK(test::database_dump(folder / "kb.db") == before);
  CHECK_FALSE(std::filesystem::exists(folder / "nowhere"));

  // The text form cannot be written (a folder stands in its place): the JSON form is not left behind.
  std::filesystem::create_directory(folder / "second.txt");
  const auto blocked = run_foonkb(folder, "--db kb.db plan --env '" + kKitchen + "' --targets '" +
                                              test::targets_file("onion_salad").string() + "' --out second.json");
  INFO(blocked.output);
  CHECK(blocked.exit_code == 4);
  CHECK(test::database_dump(folder / "kb.db") == before);
  CHECK_FALSE(std::filesystem::exists(folder / "second.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "second.json.partial"));
}
