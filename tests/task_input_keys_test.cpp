// Every input file refuses a key it does not know, naming the file and the key's JSON path (exit 2
// through the binary), and a name that is a slip of a known one gets "did you mean".
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "planner/task/grounding.h"
#include "planner/task/motion_library.h"
#include "planner/task/object_geometry.h"
#include "planner/task/physical_form.h"
#include "src/model/error.h"
#include "src/model/lexicon.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;
using nlohmann::json;

namespace {

// Writes `document` with `edit` applied to the scratch folder, and returns the file's path.
std::filesystem::path edited(const std::filesystem::path& folder, const std::string& name, json document,
                             const std::function<void(json&)>& edit) {
  edit(document);
  const std::filesystem::path path = folder / name;
  write_file(path, document.dump(1));
  return path;
}

// The database every command here runs against: the project's peanut butter sandwich.
std::string sandwich_database(const std::filesystem::path& folder) {
  const std::string database = (folder / "kb.db").string();
  REQUIRE(run_foonkb(folder, "import " + quoted(project_recipe("peanut_butter_sandwich").string()), database).exit_code == 0);
  return database;
}

void check_refused(const std::filesystem::path& folder, const std::string& arguments, const std::string& database,
                   const std::string& where) {
  const CommandResult result = run_foonkb(folder, arguments, database);
  INFO(arguments << "\n" << result.output);
  CHECK(result.exit_code == 2);
  CHECK(contains(result.output, where));
}

}  // namespace

TEST_CASE("input files refuse an unknown key with the file and its JSON path") {
  const std::filesystem::path folder = scratch_folder("task_input_keys/binary");
  const std::string database = sandwich_database(folder);
  const std::string kitchen = quoted(environment_file().string()), targets = quoted(targets_file("gyudon").string());

  const auto environment = edited(folder, "environment.json", read_json(environment_file()),
                                  [](json& d) { d["objects"][1]["colour"] = "red"; });
  check_refused(folder, "export --format pddl --env environment.json --targets " + targets, database,
                "environment.json: /objects/1/colour");
  edited(folder, "targets.json", read_json(targets_file("gyudon")), [](json& d) { d["scenes"][1]["targets"][0]["stat"] = "cut"; });
  check_refused(folder, "export --format pddl --env " + kitchen + " --targets targets.json", database,
                "targets.json: /scenes/1/targets/0/stat");
  edited(folder, "library.json", read_json(motion_library_file()), [](json& d) { d["motions"][0]["inputs"][0]["requires"] = json::object(); });
  check_refused(folder, "export --format pddl --env " + kitchen + " --targets " + targets + " --library library.json", database,
                "library.json: /motions/0/inputs/0/requires");
  write_file(folder / "plan.json", R"({"steps": [{"motion": "Pick", "object": "onion", "hand": "Left hand", "location": "Left storage"}], "step": []})");
  check_refused(folder, "validate --env " + kitchen + " --plan plan.json", database, "plan.json: /step");
  write_file(folder / "kitchen.json", R"({"objects": [{"label": "bread", "state": ["sliced"]}]})");
  check_refused(folder, "tree --goal sandwich --kitchen kitchen.json", database, "kitchen.json: /objects/0/state");
  const CommandResult kitchen_hint = run_foonkb(folder, "tree --goal sandwich --kitchen kitchen.json", database);
  CHECK(contains(kitchen_hint.output, "did you mean 'states'?"));
  write_file(folder / "state_kitchen.json", R"({"objects": [{"label": "jar", "states": [{"state": "contains", "ingredient": ["jam"]}]}]})");
  check_refused(folder, "tree --goal sandwich --kitchen state_kitchen.json", database, "state_kitchen.json: /objects/0/states/0/ingredient");
  write_file(folder / "costs.json", R"({"default": 1, "motion": {"pour": 2}})");
  check_refused(folder, "tree --goal sandwich --costs costs.json", database, "costs.json: /motion");
}

TEST_CASE("the data tables refuse an unknown key with the file and its JSON path") {
  const std::filesystem::path folder = scratch_folder("task_input_keys/tables");
  auto refused_at = [](const std::function<void()>& load, const std::string& file, const std::string& path) {
    try {
      load();
      FAIL("accepted " << file);
    } catch (const Error& error) {
      INFO(error.what());
      CHECK(error.kind() == ErrorKind::BadInput);
      CHECK(error.where().file == file);
      CHECK(error.where().field == path);
    }
  };
  const task::MotionLibrary library = task::MotionLibrary::load(motion_library_file());
  const auto grounding = edited(folder, "grounding.json", read_json(data_file("grounding.json")),
                                [](json& d) { d["objects"][0]["synonym"] = json::array(); });
  refused_at([&] { task::GroundingMap::load(grounding, library); }, grounding.string(), "/objects/0/synonym");
  const auto lexicon = edited(folder, "lexicon.json", read_json(data_file("lexicon.json")), [](json& d) { d["objects"][2]["english"] = json::array(); });
  refused_at([&] { Lexicon::load(lexicon); }, lexicon.string(), "/objects/2/english");
  const auto lexicon_top = edited(folder, "lexicon_top.json", read_json(data_file("lexicon.json")), [](json& d) { d["verbs"] = json::array(); });
  refused_at([&] { Lexicon::load(lexicon_top); }, lexicon_top.string(), "/verbs");
  const auto forms = edited(folder, "forms.json", read_json(data_file("forms.json")), [](json& d) { d["form"] = json::object(); });
  refused_at([&] { task::FormTable::load(forms); }, forms.string(), "/form");
  const auto geometry = edited(folder, "object_geometry.json", read_json(data_file("object_geometry.json")),
                               [](json& d) { d["classes"][0]["label"] = "x"; });
  refused_at([&] { task::ObjectClassTable::load(geometry); }, geometry.string(), "/classes/0/label");
}

TEST_CASE("a goal, recipe or kitchen name that is a slip gets the closest known name") {
  const std::filesystem::path folder = scratch_folder("task_input_keys/suggestions");
  const std::string database = sandwich_database(folder);
  const CommandResult goal = run_foonkb(folder, "tree --goal sandwhich", database);
  CHECK(goal.exit_code == 3);
  CHECK(contains(goal.output, "did you mean 'sandwich'?"));
  const CommandResult recipe = run_foonkb(folder, "show recipe peanut_buter_sandwich", database);
  CHECK(recipe.exit_code == 3);
  CHECK(contains(recipe.output, "did you mean 'peanut_butter_sandwich'?"));
  const CommandResult exported = run_foonkb(folder, "export --format foon --recipe peanut_butter_sandwhich", database);
  CHECK(exported.exit_code == 3);
  CHECK(contains(exported.output, "did you mean 'peanut_butter_sandwich'?"));

  const std::string kitchen = quoted(environment_file().string());
  edited(folder, "targets.json", read_json(targets_file("gyudon")), [](json& d) { d["scenes"][3]["targets"][0]["object"] = "onoin"; });
  const CommandResult target = run_foonkb(folder, "export --format pddl --env " + kitchen + " --targets targets.json", database);
  CHECK(target.exit_code == 2);
  CHECK(contains(target.output, "'onoin' is not in the kitchen"));
  CHECK(contains(target.output, "did you mean 'onion'?"));
  write_file(folder / "plan.json", R"({"steps": [{"motion": "Pick", "object": "onoin", "hand": "Left hand", "location": "Left storage"}]})");
  const CommandResult step = run_foonkb(folder, "validate --env " + kitchen + " --plan plan.json", database);
  CHECK(step.exit_code == 2);
  CHECK(contains(step.output, "did you mean 'onion'?"));
  edited(folder, "kitchen.json", read_json(environment_file()), [](json& d) { d["objects"][1]["place"] = "Rihgt storage"; });
  const CommandResult place = run_foonkb(folder, "export --format pddl --env kitchen.json --targets " + quoted(targets_file("gyudon").string()), database);
  CHECK(place.exit_code == 2);
  CHECK(contains(place.output, "did you mean 'Right storage'?"));
}
