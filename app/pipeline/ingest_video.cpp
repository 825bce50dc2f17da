#include "app/pipeline/ingest_video.h"

#include <cstdio>

#include "app/pipeline/plan_delivery.h"
#include "app/pipeline/work_files.h"
#include "importers/video/video_scenes.h"
#include "planner/perception/kitchen_lexicon.h"
#include "planner/perception/lexicon_targets.h"
#include "planner/perception/llm_targets.h"
#include "planner/perception/universe_preparations.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/world.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", seconds);
  return text;
}

// " (the first warning)", or nothing: the likely cause when a stage finds nothing to go on with.
std::string first_warning(const video::VideoScenes& scenes) {
  return scenes.warnings.empty() ? std::string() : " (" + scenes.warnings.front() + ")";
}

// The source of the plan's recipe becomes the video: the identity is the video's bytes, so the
// same video ingested again (whatever estimated or planned it) is a known source. The stored plan
// the details already hold (stored_plan.h) stays.
void describe_video_source(Source& source, const video::VideoScenes& scenes, const std::filesystem::path& video,
                           const std::filesystem::path& targets_file, const std::string& estimator) {
  nlohmann::ordered_json details = nlohmann::ordered_json::parse(source.details_json);
  details["recipe"] = source.name;
  details["duration"] = scenes.duration;
  details["fps"] = scenes.video.fps;
  details["width"] = scenes.video.width;
  details["height"] = scenes.video.height;
  details["frames_decoded"] = scenes.frames_decoded;
  details["subtitles"] = scenes.subtitle_source;
  details["scenes"] = nlohmann::json::array();
  for (const video::VideoScene& scene : scenes.scenes)
    details["scenes"].push_back({{"index", scene.index}, {"start", scene.start}, {"end", scene.end},
                                 {"relevant", scene.relevant}, {"subtitle", scene.subtitle}});
  details["targets"] = targets_file.string();
  details["estimator"] = estimator;
  source.kind = "video";
  source.path = video.string();
  source.content_hash = file_content_hash(video);
  source.details_json = details.dump();
}

// The targets with the statuses the universe's units put their ingredients into containers in (the
// cut onion a video never shows being cut), each one noted; unchanged without a database.
task::Targets with_universe_preparations(const task::Targets& targets, const std::filesystem::path& database,
                                         const task::MotionLibrary& library, const task::GroundingMap& grounding,
                                         const task::Environment& environment, Progress& progress) {
  // Store::open would create a missing file; a universe that does not exist yet has nothing to say.
  if (!Store::exists(database)) return targets;
  const Universe universe = Store::open(database).universe();
  const task::Targets completed =
      perception::with_preparations(targets, perception::UniversePreparations(universe, grounding), environment, library);
  for (size_t i = 0; i < targets.scenes.size(); ++i) {
    for (size_t j = 0; j < targets.scenes[i].targets.size(); ++j) {
      const task::TargetState& target = completed.scenes[i].targets[j];
      if (target.attributes.size() == targets.scenes[i].targets[j].attributes.size()) continue;
      std::string place;
      for (const auto& [attribute, value] : target.attributes)
        if (attribute == "place") place = value;
      // with_preparations adds the status last.
      progress.done("note: scene " + std::to_string(i + 1) + ": " + target.object + " goes into " + place + " " +
                    target.attributes.back().second + ", as the universe's units put it there");
    }
  }
  return completed;
}

}  // namespace

IngestReport ingest_video(const IngestRequest& request, const std::filesystem::path& database, Progress& progress) {
  const std::unique_ptr<task::TaskPlanner> planner = make_task_planner(request.planner, request.planner_settings);
  const std::filesystem::path& video = request.video;
  const auto library = task::MotionLibrary::load(request.library.empty() ? task::default_motion_library_path()
                                                                         : request.library);
  const auto environment = task::Environment::load(request.environment, library);
  const auto grounding = task::GroundingMap::load(task::default_grounding_path(), library);
  // The general cooking words with the grounding map's labels and the kitchen's own objects.
  const auto lexicon = perception::kitchen_lexicon(
      Lexicon::load(request.lexicon.empty() ? default_lexicon_path() : request.lexicon), grounding, environment);
  std::optional<llm::ChatClient> client;
  if (request.target_llm) client.emplace(*request.target_llm);  // Error(Usage) when the URL or the model is missing

  IngestReport report;
  report.work = request.work.empty() ? std::filesystem::path(video.string() + ".foonkb") : request.work;
  std::filesystem::create_directories(report.work);
  report.recipe = request.recipe.empty() ? video.stem().string() : request.recipe;

  // 1. Frames, subtitles, scenes, grids.
  video::PreprocessSettings settings;
  settings.sample_rate = request.fps;
  settings.ocr.language = request.language;
  settings.subtitle_file = request.subtitles;
  settings.grid_folder = report.work;
  const video::VideoScenes scenes = video::preprocess_video(
      video, settings, lexicon, [&](const video::PreprocessProgress& at) {
        progress.update("frames decoded " + std::to_string(at.frames_decoded) + "/" +
                        std::to_string(at.frames_announced) + ", subtitles " + std::to_string(at.subtitles) +
                        ", scenes " + std::to_string(at.scenes));
      });
  write_text_file(report.work / "scenes.json", nlohmann::json(scenes).dump(2) + "\n");
  size_t relevant = 0;
  for (const video::VideoScene& scene : scenes.scenes) relevant += scene.relevant ? 1 : 0;
  progress.done("frames decoded " + std::to_string(scenes.frames_decoded) + " (" + seconds_text(scenes.duration) +
                "), " + std::to_string(scenes.samples) + " sampled, " + std::to_string(scenes.subtitles.size()) +
                " subtitles (" + scenes.subtitle_source + "), scenes found " + std::to_string(scenes.scenes.size()) +
                ", " + std::to_string(relevant) + " relevant");
  for (const std::string& warning : scenes.warnings) progress.done("warning: " + warning);
  // Knowledge with a video as its source must come from the whole video: a cut-off file would
  // merge a partial recipe under the hash of its partial bytes.
  if (scenes.truncated)
    throw Error(ErrorKind::BadInput, "the video is truncated: " + scenes.warnings.front() + "; nothing merged",
                {video.string()});
  // With an LLM it is the LLM that decides which scenes are relevant.
  if (relevant == 0 && !client)
    throw Error(ErrorKind::BadInput, "no relevant scene: nothing to plan" + first_warning(scenes), {video.string()});

  // 2. Target object nodes per scene, from the scenes in their scenes.json form.
  const auto scene_input = nlohmann::json(scenes).get<perception::VideoInput>();
  perception::EstimatedTargets estimated;
  if (client) {
    nlohmann::json transcript = nlohmann::json::array();
    perception::LlmEstimateSettings estimate_settings;
    estimate_settings.irrelevant_scenes_too = true;
    perception::LlmTargetEstimator estimator(*client, library, environment, lexicon, estimate_settings);
    try {
      estimated = estimator.estimate(scene_input, report.work, report.recipe, transcript);
    } catch (...) {
      write_text_file(report.work / "llm_transcript.json", transcript.dump(2) + "\n");
      throw;
    }
    write_text_file(report.work / "llm_transcript.json", transcript.dump(2) + "\n");
  } else {
    estimated = perception::LexiconTargetEstimator(lexicon, environment).estimate(scene_input, report.recipe);
  }
  for (const std::string& note : estimated.notes) progress.done("note: " + note);
  const std::filesystem::path targets_file = report.work / "targets.json";
  write_text_file(targets_file, estimated.targets.to_json().dump(2) + "\n");
  // Read back through the planner's own reader: the file we hand on passes its schema and checks.
  const task::Targets estimated_targets = task::Targets::load(targets_file, library);
  const task::Targets targets = with_universe_preparations(estimated_targets, database, library, grounding, environment, progress);
  report.scenes = targets.scenes.size();
  for (const task::TargetScene& scene : targets.scenes) report.targets += scene.targets.size();
  progress.done("targets " + std::to_string(report.targets) + " object states over " + std::to_string(report.scenes) +
                " scenes (" + (client ? "LLM " + client->settings().model : std::string("lexicon, offline")) + ")");
  if (report.targets == 0)
    throw Error(ErrorKind::BadInput,
                "no target object state could be estimated from the " + std::to_string(relevant) +
                    " relevant scenes: nothing to plan or merge" + first_warning(scenes),
                {video.string()});

  // 3. Plan, check, write, and merge: robot-level FOON units, the video as their source, each unit
  // spanning its scene.
  const task::World world(library, environment);
  progress.update(std::string("planning round 1 (") + planner->name() + " planner)");
  const task::PlannerOutcome outcome = planner->plan(world, targets);
  // The planner's conversation is kept whatever came of it: it is how one sees why.
  if (outcome.transcript) write_text_file(report.work / "plan_transcript.json", outcome.transcript->dump(2) + "\n");
  // The LLM's round limit or its endpoint, as `foonkb plan` reports them.
  if (!outcome.solved() && outcome.transcript)
    throw Error(ErrorKind::Failed, "no plan: " + outcome.failure + "; nothing merged", {targets_file.string()});
  if (!outcome.solved())
    throw Error(ErrorKind::BadInput, "no plan reaches the video's targets: " + outcome.failure, {targets_file.string()});
  const std::string estimator = client ? "llm " + client->settings().model : std::string("lexicon");
  const task::PlanProvenance provenance{targets_file.string(), outcome.planner, outcome.model, utc_now_iso8601()};
  report.merged = deliver_plan(world, targets, outcome.plan, provenance, PlanFiles::beside(report.work / "plan.json"),
                               request.merge ? std::optional(database) : std::nullopt,
                               [&](Source& source) {
                                 describe_video_source(source, scenes, video, targets_file, estimator);
                               })
                      .merged;
  report.plan_steps = outcome.plan.steps.size();
  std::string planned = "planning rounds " + std::to_string(outcome.rounds + 1) + " (" + outcome.planner + "), " +
                        std::to_string(report.plan_steps) + " steps";
  for (const std::string& note : outcome.notes) planned += ", " + note;
  progress.done(planned + "; validator: every step holds");
  return report;
}

}  // namespace foonkb::pipeline
