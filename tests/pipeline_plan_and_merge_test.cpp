// plan_and_merge through the pipeline library: a sample recipe planned, checked, written and merged
// once; the knowledge base left alone when told to, when no plan is found and when the endpoint
// fails; planner names that do not exist refused before anything is read or written.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "app/pipeline/ingest_video.h"
#include "app/pipeline/plan_and_merge.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/plan.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/error.h"
#include "src/store/store.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/project_files.h"
#include "tests/support/openai_test_server.h"

using namespace foonkb;

namespace {

const std::filesystem::path kitchen_file = test::data_file("environments/dual_ur3e.json");

pipeline::PlanRequest tomato_salad(const std::filesystem::path& folder) {
  pipeline::PlanRequest request;
  request.environment = kitchen_file;
  request.targets = test::data_file("recipes/tomato_salad/targets.json");
  request.out = folder / "plan.json";
  return request;
}

}  // namespace

TEST_CASE("plan_and_merge of a sample recipe merges one unit a step, and running it again adds nothing") {
  const auto folder = test::scratch_folder("pipeline_plan_and_merge");
  const auto database = folder / "kb.db";
  pipeline::ProgressLog progress;
  const pipeline::PlanReport report = pipeline::plan_and_merge(tomato_salad(folder), database, progress);
  INFO(report.outcome.failure);
  REQUIRE(report.outcome.solved());
  CHECK(report.outcome.planner == "offline");
  CHECK(report.recipe == "tomato_salad");
  REQUIRE(report.outcome.plan.steps.size() == 9);
  CHECK_FALSE(report.transcript);
  // The kitchen states no forms: the notes name the ones the forms table gave (data/forms.json:
  // seasoning is a powder, rice granular).
  auto noted = [&](const std::string& note) {
    return std::find(report.outcome.notes.begin(), report.outcome.notes.end(), note) != report.outcome.notes.end();
  };
  CHECK(noted("form inferred: seasoning (powder)"));
  CHECK(noted("form inferred: rice (granular)"));

  // The files: the plan as JSON and as text, both readable and holding from the kitchen's start.
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const task::World world(library, task::Environment::load(kitchen_file, library));
  CHECK(report.files.json == folder / "plan.json");
  CHECK(report.files.text == folder / "plan.txt");
  const task::Plan written = task::read_plan(report.files.json, library);
  CHECK(written.recipe == "tomato_salad");
  CHECK(task::plan_to_text(written, library) == task::plan_to_text(report.outcome.plan, library));
  CHECK(task::Validator(world).validate(task::read_plan(report.files.text, library)).ok());

  // The knowledge base: one plan source whose units are the plan's steps.
  REQUIRE(report.merged);
  CHECK_FALSE(report.merged->source_was_known);
  CHECK(report.merged->units_seen == 9);
  CHECK(report.merged->units_new > 0);
  {
    Store store = Store::open(database);
    CHECK(store.stats().units == report.merged->units_new);
    const auto recipe = store.recipe("tomato_salad");
    REQUIRE(recipe);
    CHECK(recipe->source.kind == "plan");
    CHECK(recipe->units.size() == 9);
  }

  const std::string before = test::database_dump(database);
  const pipeline::PlanReport again = pipeline::plan_and_merge(tomato_salad(folder), database, progress);
  REQUIRE(again.merged);
  CHECK(again.merged->source_was_known);
  CHECK(again.merged->units_new == 0);
  CHECK(test::database_dump(database) == before);
}

TEST_CASE("plan_and_merge without merging writes the plan files and creates no database") {
  const auto folder = test::scratch_folder("pipeline_plan_no_merge");
  pipeline::PlanRequest request = tomato_salad(folder);
  request.merge = false;
  pipeline::ProgressLog progress;
  const pipeline::PlanReport report = pipeline::plan_and_merge(request, folder / "kb.db", progress);
  REQUIRE(report.outcome.solved());
  CHECK_FALSE(report.merged);
  CHECK(std::filesystem::exists(folder / "plan.json"));
  CHECK(std::filesystem::exists(folder / "plan.txt"));
  CHECK_FALSE(std::filesystem::exists(folder / "kb.db"));
}

TEST_CASE("plan_and_merge whose search stops at its limit reports why and writes nothing") {
  const auto folder = test::scratch_folder("pipeline_plan_limit");
  pipeline::PlanRequest request = tomato_salad(folder);
  request.planner_settings.offline.max_expansions = 1;
  pipeline::ProgressLog progress;
  const pipeline::PlanReport report = pipeline::plan_and_merge(request, folder / "kb.db", progress);
  CHECK(report.outcome.status == task::OutcomeStatus::LimitReached);
  CHECK_THAT(report.outcome.failure, Catch::Contains("search limit"));
  CHECK_FALSE(report.merged);
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "kb.db"));
}

TEST_CASE("plan_and_merge with the llm planner and a failing endpoint keeps the transcript, nothing else") {
  const auto folder = test::scratch_folder("pipeline_plan_llm_endpoint");
  test::OpenAiTestServer server;
  server.enqueue(test::OpenAiTestServer::error(500, "the model is down"));
  pipeline::PlanRequest request = tomato_salad(folder);
  request.planner = "llm";
  request.planner_settings.chat.base_url = server.base_url();
  request.planner_settings.chat.model = "test-model";
  request.planner_settings.chat.max_retries = 0;
  pipeline::ProgressLog progress;
  const pipeline::PlanReport report = pipeline::plan_and_merge(request, folder / "kb.db", progress);
  CHECK(report.outcome.status == task::OutcomeStatus::EndpointFailed);
  CHECK(report.outcome.planner == "llm");
  CHECK(report.outcome.model == "test-model");
  CHECK_THAT(report.outcome.failure, Catch::Contains("500"));
  REQUIRE(report.transcript);
  CHECK(*report.transcript == folder / "plan.transcript.json");
  const nlohmann::json transcript = nlohmann::json::parse(test::read_file(*report.transcript));
  REQUIRE(transcript["rounds"].size() == 1);
  CHECK(transcript["rounds"][0].contains("error"));
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "kb.db"));
}

TEST_CASE("a planner name that does not exist is refused, naming the known ones, before anything is touched") {
  const auto folder = test::scratch_folder("pipeline_unknown_planner");
  const auto refused = [](const std::function<void()>& run) {
    try {
      run();
    } catch (const Error& error) {
      CHECK(error.kind() == ErrorKind::Usage);
      CHECK_THAT(std::string(error.what()), Catch::Contains("unknown planner 'astar'") && Catch::Contains("offline, llm"));
      return true;
    }
    return false;
  };
  CHECK(refused([] { pipeline::make_task_planner("astar", {}); }));

  pipeline::ProgressLog progress;
  pipeline::PlanRequest plan = tomato_salad(folder);
  plan.planner = "astar";
  CHECK(refused([&] { pipeline::plan_and_merge(plan, folder / "kb.db", progress); }));

  pipeline::IngestRequest ingest;
  ingest.video = test::data_file("samples/gyudon.mp4");
  ingest.subtitles = test::data_file("samples/gyudon.srt");
  ingest.environment = kitchen_file;
  ingest.work = folder / "work";
  ingest.planner = "astar";
  CHECK(refused([&] { pipeline::ingest_video(ingest, folder / "kb.db", progress); }));

  CHECK(progress.lines().empty());
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "work"));
  CHECK_FALSE(std::filesystem::exists(folder / "kb.db"));
  pipeline::TaskPlannerSettings settings;
  settings.chat.base_url = "http://127.0.0.1:9/v1";  // never asked: constructing a planner sends nothing
  settings.chat.model = "test-model";
  for (const std::string_view name : pipeline::task_planner_names())
    CHECK(pipeline::make_task_planner(name, settings)->name() == name);
}
