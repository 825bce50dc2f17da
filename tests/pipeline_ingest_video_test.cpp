// ingest_video through the pipeline library: the committed sample video with its subtitle file
// (no OCR) gives the expected targets, a plan that holds, and the video merged as a source once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "app/pipeline/ingest_video.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/plan.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/content_hash.h"
#include "src/store/store.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/project_files.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;

namespace {


using test::read_json;

bool has_line(const pipeline::ProgressLog& progress, const std::string& part) {
  return std::any_of(progress.lines().begin(), progress.lines().end(),
                     [&](const std::string& line) { return line.find(part) != std::string::npos; });
}

}  // namespace

TEST_CASE("ingest_video of the sample with its subtitle file: a validated plan and the video merged once") {
  const auto folder = test::scratch_folder("pipeline_ingest_sample");
  const auto database = folder / "kb.db";
  const nlohmann::json truth = read_json(test::data_file("samples/gyudon.truth.json"));
  pipeline::IngestRequest request;
  request.video = test::data_file("samples/gyudon.mp4");
  request.subtitles = test::data_file("samples/gyudon.srt");
  request.environment = test::data_file("environments/dual_ur3e.json");
  request.work = folder / "work";

  pipeline::ProgressLog progress;
  const pipeline::IngestReport report = pipeline::ingest_video(request, database, progress);
  CHECK(report.work == folder / "work");
  CHECK(report.recipe == "gyudon");
  CHECK(report.scenes == truth["scenes"].size());
  CHECK(has_line(progress, "scenes found 11, 8 relevant"));
  CHECK(has_line(progress, "note: scene 7"));
  CHECK(has_line(progress, "validator: every step holds"));

  // The work folder: the targets the truth expects, and a plan that holds.
  const nlohmann::json targets = read_json(report.work / "targets.json");
  CHECK(test::targets_by_scene(targets).dump(1) == test::sorted_expected_targets(truth["expected_targets"]).dump(1));
  size_t expected_targets = 0;
  for (const auto& scene : truth["expected_targets"]) expected_targets += scene["targets"].size();
  CHECK(report.targets == expected_targets);
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const task::World world(library, task::Environment::load(request.environment, library));
  const task::Plan plan = task::read_plan(report.work / "plan.json", library);
  REQUIRE_FALSE(plan.steps.empty());
  CHECK(plan.steps.size() == report.plan_steps);
  CHECK(task::Validator(world).validate(plan).ok());
  CHECK(task::plan_to_text(task::read_plan(report.work / "plan.txt", library), library) == task::plan_to_text(plan, library));

  // The knowledge base: the video as the one source, a unit a step.
  REQUIRE(report.merged);
  CHECK_FALSE(report.merged->source_was_known);
  CHECK(report.merged->units_seen == report.plan_steps);
  CHECK(report.merged->units_new > 0);
  {
    Store store = Store::open(database);
    const auto recipes = store.recipes();
    REQUIRE(recipes.size() == 1);
    CHECK(recipes[0].kind == "video");
    CHECK(recipes[0].name == "gyudon");
    const auto recipe = store.recipe("gyudon");
    REQUIRE(recipe);
    CHECK(recipe->source.content_hash == content_hash(test::read_file(request.video)));
    const nlohmann::json details = nlohmann::json::parse(recipe->source.details_json);
    CHECK(details["estimator"] == "lexicon");
    CHECK(details["planner"] == "offline");
    CHECK(details["subtitles"] == request.subtitles.string());
    CHECK(recipe->units.size() == report.plan_steps);
  }

  const std::string before = test::database_dump(database);
  const pipeline::IngestReport again = pipeline::ingest_video(request, database, progress);
  REQUIRE(again.merged);
  CHECK(again.merged->source_was_known);
  CHECK(again.merged->units_new == 0);
  CHECK(test::database_dump(database) == before);
}
