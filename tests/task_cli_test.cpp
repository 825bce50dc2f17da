// The task commands end to end through the foonkb binary: validate's exit codes, and bad
// environment, targets and plan files (not JSON, against the schema, unknown names) failing with
// exit 2, the file and the JSON path, and the knowledge base left exactly as it was.
#include <catch2/catch.hpp>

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

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

struct BadFile {
  std::string name, text, where;  // `where`: the file and JSON path the message must name
};

}  // namespace

TEST_CASE("validate exits 0 only when every step holds, else 2 naming the failing step") {
  const auto folder = test::scratch_folder("task_cli_validate");
  const auto planned = run_foonkb(folder, "plan --no-merge --env '" + kKitchen + "' --targets '" + kTargets + "' --out plan.json");
  INFO(planned.output);
  REQUIRE(planned.exit_code == 0);
  const auto good = run_foonkb(folder, "validate --env '" + kKitchen + "' --plan plan.json");
  CHECK(good.exit_code == 0);
  CHECK(contains(good.output, "plan holds: 9 steps"));
  CHECK(run_foonkb(folder, "validate --env '" + kKitchen + "' --plan plan.txt").exit_code == 0);

  // The text form with the knife picked by the wrong hand: step 4 fails, with the mismatch.
  test::write_file(folder / "wrong_hand.txt", replaced(test::read_file(folder / "plan.txt"), "Pick | knife | Right hand", "Pick | knife | Left hand"));
  const auto wrong = run_foonkb(folder, "validate --env '" + kKitchen + "' --plan wrong_hand.txt");
  INFO(wrong.output);
  CHECK(wrong.exit_code == 2);
  CHECK(contains(wrong.output, "step 4 fails (precondition): Pick | knife | Left hand | Right storage"));
  CHECK(contains(wrong.output, "Left hand cannot reach Right storage; it reaches Left storage, Workspace"));
  CHECK(contains(wrong.output, "wrong_hand.txt:"));
}

TEST_CASE("bad environment, targets and plan files: exit 2 with the file and JSON path, nothing merged") {
  const auto folder = test::scratch_folder("task_cli_bad_input");
  const std::string kitchen = test::read_file(kKitchen), targets = test::read_file(kTargets);
  // A knowledge base with one plan in it, which no failing command may change.
  REQUIRE(run_foonkb(folder, "--db kb.db plan --env '" + kKitchen + "' --targets '" + kTargets + "' --out first.json").exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");
  REQUIRE(contains(before, "tomato_salad"));

  const std::vector<BadFile> environments = {
      {"env_not_json.json", kitchen.substr(0, kitchen.size() / 2), "env_not_json.json:"},
      {"env_schema.json", replaced(kitchen, R"("type": "tool", "use": "cut")", R"("type": "weapon", "use": "cut")"),
       "env_schema.json: /objects/0/type"},
      {"env_unknown_place.json", replaced(kitchen, R"("place": "Right storage",)", R"("place": "Top shelf",)"),
       "env_unknown_place.json: /objects/0/place"},
  };
  const std::vector<BadFile> target_files = {
      {"targets_not_json.json", "{\"recipe\": ", "targets_not_json.json:"},
      {"targets_schema.json", replaced(targets, R"("relevant": true)", R"("relevant": "yes")"), "targets_schema.json: /scenes/0/relevant"},
      {"targets_unknown.json", replaced(targets, R"("object": "tomato", "status")", R"("object": "tomatillo", "status")"),
       "targets_unknown.json: /scenes/0/targets/0/object"},
  };
  for (const BadFile& file : environments) {
    test::write_file(folder / file.name, file.text);
    for (const std::string& command : {"--db kb.db plan --env " + file.name + " --targets '" + kTargets + "' --out out.json",
                                       "--db kb.db plan --no-merge --env " + file.name + " --targets '" + kTargets + "' --out out.json",
                                       "validate --env " + file.name + " --plan first.json"}) {
      const auto result = run_foonkb(folder, command);
      INFO(command << "\n" << result.output);
      CHECK(result.exit_code == 2);
      CHECK(contains(result.output, file.where));
    }
  }
  for (const BadFile& file : target_files) {
    test::write_file(folder / file.name, file.text);
    for (const std::string& command : {"--db kb.db plan --env '" + kKitchen + "' --targets " + file.name + " --out out.json",
                                       "--db kb.db plan --no-merge --env '" + kKitchen + "' --targets " + file.name + " --out out.json"}) {
      const auto result = run_foonkb(folder, command);
      INFO(command << "\n" << result.output);
      CHECK(result.exit_code == 2);
      CHECK(contains(result.output, file.where));
    }
  }
  const std::string plan = test::read_file(folder / "first.json");
  const std::vector<BadFile> plans = {
      {"plan_not_json.json", plan.substr(0, plan.size() / 2), "plan_not_json.json:"},
      {"plan_schema.json", replaced(plan, R"("motion": "Pick")", R"("motion": 7)"), "plan_schema.json: /steps/0/motion"},
      {"plan_unknown.json", replaced(plan, R"("object": "knife")", R"("object": "saffron")"), "plan_unknown.json: /steps/3/object"},
  };
  for (const BadFile& file : plans) {
    test::write_file(folder / file.name, file.text);
    const auto result = run_foonkb(folder, "validate --env '" + kKitchen + "' --plan " + file.name);
    INFO(file.name << "\n" << result.output);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.output, file.where));
  }
  CHECK_FALSE(std::filesystem::exists(folder / "out.json"));
  CHECK(test::database_dump(folder / "kb.db") == before);
}
