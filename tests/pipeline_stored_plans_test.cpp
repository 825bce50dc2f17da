// Plans as knowledge, through the pipeline library and the binary: a planned and an ingested recipe
// keep their kitchen, targets and steps in the knowledge base, are re-planned in a kitchen of another
// layout as sources of their own, and are listed by `foonkb plans`; an unknown recipe is exit 3 with
// the database unchanged, and a recipe imported from a FOON file says it has no stored targets.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "app/pipeline/ingest_video.h"
#include "app/pipeline/plan_and_merge.h"
#include "app/pipeline/stored_plans.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/plan.h"
#include "planner/task/stored_plan.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/error.h"
#include "src/store/store.h"
#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::quoted;
using test::run_foonkb;

namespace {

const std::filesystem::path kitchen_file = test::data_file("environments/dual_ur3e.json");
const std::filesystem::path mirrored_kitchen_file = test::data_file("environments/dual_ur3e_mirrored.json");

pipeline::PlanRequest plan_request(const std::filesystem::path& kitchen, const std::filesystem::path& out) {
  pipeline::PlanRequest request;
  request.environment = kitchen;
  request.out = out;
  return request;
}

// The stored plans of `recipe`, oldest first.
std::vector<task::StoredPlan> stored_plans(const std::filesystem::path& database, const std::string& recipe) {
  std::vector<task::StoredPlan> plans;
  for (const SourceRecord& record : Store::open(database).sources(recipe))
    if (auto plan = task::read_stored_plan(record.source)) plans.push_back(*plan);
  return plans;
}

std::vector<std::vector<std::string>> tab_separated_lines(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream input(text);
  for (std::string line; std::getline(input, line);) {
    std::vector<std::string> fields;
    std::istringstream fields_input(line);
    for (std::string field; std::getline(fields_input, field, '\t');) fields.push_back(field);
    lines.push_back(fields);
  }
  return lines;
}

// The plan holds in `kitchen` and every place it names is one of that kitchen's.
void check_holds_in(const task::Plan& plan, const std::filesystem::path& kitchen) {
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const task::Environment environment = task::Environment::load(kitchen, library);
  CHECK(task::Validator(task::World(library, environment)).validate(plan).ok());
}

}  // namespace

TEST_CASE("a planned recipe keeps its kitchen, targets and steps, and is re-planned in a kitchen of another layout") {
  const auto folder = test::scratch_folder("pipeline_stored_plans_replan");
  const auto database = folder / "kb.db";
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  pipeline::ProgressLog progress;
  pipeline::PlanRequest first = plan_request(kitchen_file, folder / "plan.json");
  first.targets = test::targets_file("tomato_salad");
  const pipeline::PlanReport planned = pipeline::plan_and_merge(first, database, progress);
  REQUIRE(planned.outcome.solved());
  REQUIRE(planned.merged);

  // What the knowledge base keeps: the kitchen, the planner, the targets and the steps as planned.
  {
    const auto stored = stored_plans(database, "tomato_salad");
    REQUIRE(stored.size() == 1);
    CHECK(stored[0].source_kind == "plan");
    CHECK(stored[0].kitchen == "dual_ur3e");
    CHECK(stored[0].kitchen_file == kitchen_file.string());
    CHECK(stored[0].kitchen_hash == task::kitchen_hash(task::Environment::load(kitchen_file, library)));
    CHECK(stored[0].planner == "offline");
    CHECK(stored[0].steps == 9);
    CHECK_FALSE(stored[0].time.empty());
    CHECK(stored[0].read_targets(library).to_json() == task::Targets::load(first.targets, library).to_json());
    CHECK(task::plan_to_text(stored[0].read_plan(library), library) == task::plan_to_text(planned.outcome.plan, library));
  }

  // Re-planned from the knowledge base in the mirrored kitchen: a plan of its own, merged as a new source.
  pipeline::PlanRequest again = plan_request(mirrored_kitchen_file, folder / "mirrored.json");
  again.recipe = "tomato_salad";
  const pipeline::PlanReport replanned = pipeline::plan_and_merge(again, database, progress);
  INFO(replanned.outcome.failure);
  REQUIRE(replanned.outcome.solved());
  CHECK(replanned.recipe == "tomato_salad");
  CHECK(replanned.targets_file == "knowledge base recipe tomato_salad");
  const task::Plan mirrored_plan = task::read_plan(folder / "mirrored.json", library);
  check_holds_in(mirrored_plan, mirrored_kitchen_file);
  CHECK(contains(task::plan_to_text(mirrored_plan, library), "Left shelf"));
  CHECK_FALSE(contains(task::plan_to_text(mirrored_plan, library), "Right storage"));
  REQUIRE(replanned.merged);
  CHECK_FALSE(replanned.merged->source_was_known);
  CHECK(replanned.merged->units_new > 0);
  const auto stored = stored_plans(database, "tomato_salad");
  REQUIRE(stored.size() == 2);
  CHECK(stored[1].kitchen == "dual_ur3e_mirrored");
  CHECK(stored[1].steps == mirrored_plan.steps.size());
  CHECK(stored[1].targets == stored[0].targets);

  // The same re-plan again is a known source: nothing changes.
  const std::string before = test::database_dump(database);
  const pipeline::PlanReport known = pipeline::plan_and_merge(again, database, progress);
  REQUIRE(known.merged);
  CHECK(known.merged->source_was_known);
  CHECK(test::database_dump(database) == before);

  // find_stored_plan prefers the one planned in the given kitchen, else the newest.
  CHECK(pipeline::find_stored_plan(database, "tomato_salad").kitchen == "dual_ur3e_mirrored");
  CHECK(pipeline::find_stored_plan(database, "tomato_salad", stored[0].kitchen_hash).kitchen == "dual_ur3e");

  // foonkb plans lists both, tab-separated, and as JSON.
  const auto listed = run_foonkb(folder, "plans", database.string());
  INFO(listed.output);
  REQUIRE(listed.exit_code == 0);
  const auto lines = tab_separated_lines(listed.output);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == std::vector<std::string>{"tomato_salad", "dual_ur3e", "offline", "9 steps", "plan", stored[0].time});
  CHECK(lines[1] == std::vector<std::string>{"tomato_salad", "dual_ur3e_mirrored", "offline",
                                             std::to_string(mirrored_plan.steps.size()) + " steps", "plan", stored[1].time});
  const auto as_json = run_foonkb(folder, "plans --json", database.string());
  REQUIRE(as_json.exit_code == 0);
  const nlohmann::json plans = nlohmann::json::parse(as_json.output);
  REQUIRE(plans.size() == 2);
  CHECK(plans[1]["kitchen"] == "dual_ur3e_mirrored");
  CHECK(plans[1]["steps"] == mirrored_plan.steps.size());
  CHECK(plans[1]["source"] == "plan");
}

TEST_CASE("an ingested recipe is re-planned in a kitchen of another layout from what the knowledge base keeps") {
  const auto folder = test::scratch_folder("pipeline_stored_plans_ingested");
  const auto database = folder / "kb.db";
  pipeline::IngestRequest ingest;
  ingest.video = test::data_file("samples/gyudon.mp4");
  ingest.subtitles = test::data_file("samples/gyudon.srt");
  ingest.environment = kitchen_file;
  ingest.work = folder / "work";
  pipeline::ProgressLog progress;
  const pipeline::IngestReport ingested = pipeline::ingest_video(ingest, database, progress);
  REQUIRE(ingested.merged);
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  {
    const auto stored = stored_plans(database, "gyudon");
    REQUIRE(stored.size() == 1);
    CHECK(stored[0].source_kind == "video");
    CHECK(stored[0].steps == ingested.plan_steps);
    CHECK(stored[0].read_targets(library).to_json() == task::Targets::load(ingested.work / "targets.json", library).to_json());
  }

  const auto replanned = run_foonkb(folder,
                                    "plan --recipe gyudon --env " + quoted(mirrored_kitchen_file.string()) + " --out mirrored.json",
                                    database.string());
  INFO(replanned.output);
  REQUIRE(replanned.exit_code == 0);
  CHECK(contains(replanned.output, "steps for gyudon"));
  check_holds_in(task::read_plan(folder / "mirrored.json", library), mirrored_kitchen_file);
  const auto lines = tab_separated_lines(run_foonkb(folder, "plans", database.string()).output);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0][1] == "dual_ur3e");
  CHECK(lines[0][4] == "video");
  CHECK(lines[1][1] == "dual_ur3e_mirrored");
  CHECK(lines[1][4] == "plan");
}

TEST_CASE("re-planning an unknown or an imported recipe fails naming it and changes nothing") {
  const auto folder = test::scratch_folder("pipeline_stored_plans_bad");
  const std::string kitchen = quoted(mirrored_kitchen_file.string());
  // Without a knowledge base: not found, and none is created.
  const auto no_database = run_foonkb(folder, "plan --recipe tomato_salad --env " + kitchen + " --out out.json",
                                      (folder / "kb.db").string());
  CHECK(no_database.exit_code == 3);
  CHECK(contains(no_database.output, "tomato_salad"));
  CHECK_FALSE(std::filesystem::exists(folder / "kb.db"));

  // A knowledge base with a plan and an imported FOON file in it.
  const std::string database = (folder / "kb.db").string();
  REQUIRE(run_foonkb(folder, "plan --env " + quoted(kitchen_file.string()) + " --targets " +
                                 quoted(test::targets_file("tomato_salad").string()) + " --out first.json",
                     database)
              .exit_code == 0);
  REQUIRE(run_foonkb(folder, "import " + quoted(test::project_recipe("miso_soup").string()), database).exit_code == 0);
  const std::string before = test::database_dump(database);

  const auto unknown = run_foonkb(folder, "plan --recipe tomato_soup --env " + kitchen + " --out out.json", database);
  INFO(unknown.output);
  CHECK(unknown.exit_code == 3);
  CHECK(contains(unknown.output, "no recipe 'tomato_soup'"));
  pipeline::ProgressLog progress;
  pipeline::PlanRequest request = plan_request(mirrored_kitchen_file, folder / "out.json");
  request.recipe = "tomato_soup";
  try {
    pipeline::plan_and_merge(request, database, progress);
    FAIL("an unknown recipe was planned");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::NotFound);
  }

  const auto imported = run_foonkb(folder, "plan --recipe miso_soup --env " + kitchen + " --out out.json", database);
  INFO(imported.output);
  CHECK(imported.exit_code == 2);
  CHECK(contains(imported.output, "recipe 'miso_soup' is a foon-text source with no stored plan or targets"));

  const auto both = run_foonkb(folder, "plan --recipe tomato_salad --targets " + quoted(test::targets_file("tomato_salad").string()) +
                                           " --env " + kitchen + " --out out.json", database);
  CHECK(both.exit_code == 1);
  const auto neither = run_foonkb(folder, "plan --env " + kitchen + " --out out.json", database);
  CHECK(neither.exit_code == 1);
  CHECK(contains(neither.output, "--targets FILE or --recipe NAME"));

  CHECK_FALSE(std::filesystem::exists(folder / "out.json"));
  CHECK(test::database_dump(database) == before);
  // The imported recipe is no stored plan: plans lists the one plan only.
  const auto lines = tab_separated_lines(run_foonkb(folder, "plans", database).output);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0][0] == "tomato_salad");
}
