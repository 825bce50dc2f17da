// foonkb ingest VIDEO --env ENV: a subtitled cooking video -> scenes -> target object nodes -> a
// validated robot plan -> robot-level FOON units merged into the knowledge base, the video as
// their source. Every stage writes its value into the work folder (<video>.foonkb/ by default):
// scenes.json and one scene_NN.jpg grid per scene, targets.json, plan.json and plan.txt, and
// llm_transcript.json when an LLM estimated the targets. The merge is one transaction; the same
// video ingested again is a known source and adds nothing.
//
// Tesseract uses OpenMP, which reads OMP_THREAD_LIMIT only when the library loads, before main();
// setenv() in the process is too late (measured: 7 threads with it, 4 without). So when OCR is
// needed and the variable is unset, the command re-executes itself once with OMP_THREAD_LIMIT=1.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "importers/video/video_scenes.h"
#include "planner/llm/chat_client.h"
#include "planner/perception/lexicon_targets.h"
#include "planner/perception/llm_targets.h"
#include "planner/task/offline_planner.h"
#include "planner/task/robot_foon.h"
#include "planner/task/validator.h"
#include "app/cli/command.h"
#include "app/cli/command_files.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {

namespace {

struct IngestOptions {
  std::string video, environment, subtitles, language = "auto", work, recipe, lexicon, library;
  double fps = 2;
  std::string llm_url, model;
  bool no_merge = false;
};

// Progress on the terminal: one rewritten line on a TTY, milestone lines otherwise.
class Progress {
 public:
  Progress() : tty_(isatty(fileno(stderr)) != 0) {}
  void update(const std::string& line) {
    if (tty_) std::cerr << "\r\033[K" << line << std::flush;
  }
  void done(const std::string& line) {
    if (tty_) std::cerr << "\r\033[K";
    std::cerr << line << "\n";
  }

 private:
  bool tty_;
};

// Re-executes this process with OMP_THREAD_LIMIT=1 (see the file comment); returns when it
// cannot, and the run goes on, only slower.
void restart_with_single_omp_thread() {
  if (std::getenv("OMP_THREAD_LIMIT")) return;
  std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> arguments;
  for (std::string argument; std::getline(cmdline, argument, '\0');) arguments.push_back(argument);
  if (arguments.empty()) return;
  std::vector<char*> pointers;
  for (std::string& argument : arguments) pointers.push_back(argument.data());
  pointers.push_back(nullptr);
  setenv("OMP_THREAD_LIMIT", "1", 1);
  execv("/proc/self/exe", pointers.data());
}

// The plan as robot-level FOON with the video as its source: the identity is the video's bytes,
// so the same video ingested again (whatever estimated or planned it) is a known source.
Recipe video_recipe(const task::World& world, const task::Plan& plan, const task::Targets& targets,
                    const video::VideoScenes& scenes, const std::filesystem::path& video,
                    const std::filesystem::path& targets_file, const std::string& estimator) {
  Recipe recipe = task::plan_to_recipe(world, plan, &targets,
                                       task::PlanProvenance{targets_file.string(), "offline", "", utc_now_iso8601()});
  nlohmann::ordered_json details;
  details["recipe"] = recipe.source.name;
  details["duration"] = scenes.duration;
  details["fps"] = scenes.video.fps;
  details["width"] = scenes.video.width;
  details["height"] = scenes.video.height;
  details["frames_decoded"] = scenes.frames_decoded;
  details["subtitles"] = scenes.subtitle_source;
  details["scenes"] = nlohmann::json::array();
  for (const video::Scene& scene : scenes.scenes)
    details["scenes"].push_back({{"index", scene.index}, {"start", scene.start}, {"end", scene.end},
                                 {"relevant", scene.relevant}, {"subtitle", scene.subtitle}});
  details["targets"] = targets_file.string();
  details["estimator"] = estimator;
  details["planner"] = "offline";
  details["steps"] = plan.steps.size();
  details["time"] = utc_now_iso8601();
  recipe.source.kind = "video";
  recipe.source.path = video.string();
  recipe.source.content_hash = file_content_hash(video);
  recipe.source.details_json = details.dump();
  return recipe;
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", seconds);
  return text;
}

void run_ingest(const IngestOptions& options, const GlobalOptions& global) {
  if (options.subtitles.empty()) restart_with_single_omp_thread();
  Progress progress;
  const std::filesystem::path video = options.video;
  const auto library = task::MotionLibrary::load(options.library.empty() ? task::default_motion_library_path()
                                                                          : std::filesystem::path(options.library));
  const auto environment = task::Environment::load(options.environment, library);
  const auto lexicon = video::Lexicon::load(options.lexicon.empty() ? video::default_lexicon_path()
                                                                    : std::filesystem::path(options.lexicon));
  std::optional<llm::ChatClient> client;
  if (!options.llm_url.empty() || !options.model.empty() || std::getenv("FOONKB_LLM_URL")) {
    llm::ChatSettings settings{options.llm_url, options.model};
    settings.fill_from_environment();
    client.emplace(settings);  // Error(Usage) when the URL or the model is missing
  }

  const std::filesystem::path work = options.work.empty() ? std::filesystem::path(video.string() + ".foonkb")
                                                          : std::filesystem::path(options.work);
  std::filesystem::create_directories(work);
  const std::string recipe = options.recipe.empty() ? video.stem().string() : options.recipe;

  // 1. Frames, subtitles, scenes, grids.
  video::PreprocessSettings settings;
  settings.sample_rate = options.fps;
  settings.ocr.language = options.language;
  settings.subtitle_file = options.subtitles;
  settings.grid_folder = work;
  const video::VideoScenes scenes = video::preprocess_video(
      video, settings, lexicon, [&](const video::PreprocessProgress& at) {
        progress.update("frames decoded " + std::to_string(at.frames_decoded) + "/" +
                        std::to_string(at.frames_announced) + ", subtitles " + std::to_string(at.subtitles) +
                        ", scenes " + std::to_string(at.scenes));
      });
  write_text_file(work / "scenes.json", nlohmann::json(scenes).dump(2) + "\n");
  size_t relevant = 0;
  for (const video::Scene& scene : scenes.scenes) relevant += scene.relevant ? 1 : 0;
  progress.done("frames decoded " + std::to_string(scenes.frames_decoded) + " (" + seconds_text(scenes.duration) +
                "), " + std::to_string(scenes.samples) + " sampled, " + std::to_string(scenes.subtitles.size()) +
                " subtitles (" + scenes.subtitle_source + "), scenes found " + std::to_string(scenes.scenes.size()) +
                ", " + std::to_string(relevant) + " relevant");
  for (const std::string& warning : scenes.warnings) std::cerr << "warning: " << warning << "\n";
  // Knowledge with a video as its source must come from the whole video: a cut-off file would
  // merge a partial recipe under the hash of its partial bytes.
  if (scenes.truncated)
    throw Error(ErrorKind::BadInput, "the video is truncated: " + scenes.warnings.front() + "; nothing merged",
                {video.string()});
  if (relevant == 0)
    throw Error(ErrorKind::BadInput,
                "no relevant scene: nothing to plan" +
                    (scenes.warnings.empty() ? std::string() : " (" + scenes.warnings.front() + ")"),
                {video.string()});

  // 2. Target object nodes per scene.
  perception::EstimatedTargets estimated;
  if (client) {
    nlohmann::json transcript = nlohmann::json::array();
    perception::LlmTargetEstimator estimator(*client, library, environment, lexicon);
    try {
      estimated = estimator.estimate(scenes, work, recipe, transcript);
    } catch (...) {
      write_text_file(work / "llm_transcript.json", transcript.dump(2) + "\n");
      throw;
    }
    write_text_file(work / "llm_transcript.json", transcript.dump(2) + "\n");
  } else {
    estimated = perception::LexiconTargetEstimator(lexicon, environment).estimate(scenes, recipe);
  }
  for (const std::string& note : estimated.notes) std::cerr << "note: " << note << "\n";
  const std::filesystem::path targets_file = work / "targets.json";
  write_text_file(targets_file, estimated.targets.to_json().dump(2) + "\n");
  // Read back through the planner's own reader: the file we hand on passes its schema and checks.
  const task::Targets targets = task::Targets::load(targets_file, library);
  size_t target_count = 0;
  for (const task::TargetScene& scene : targets.scenes) target_count += scene.targets.size();
  std::cerr << "targets " << target_count << " object states over " << targets.scenes.size() << " scenes ("
            << (client ? "LLM " + client->settings().model : std::string("lexicon, offline")) << ")\n";
  if (target_count == 0)
    throw Error(ErrorKind::BadInput,
                "no target object state could be estimated from the " + std::to_string(relevant) +
                    " relevant scenes: nothing to plan or merge" +
                    (scenes.warnings.empty() ? std::string() : " (" + scenes.warnings.front() + ")"),
                {video.string()});

  // 3. Plan and validate.
  const task::World world(library, environment);
  progress.update("planning round 1 (offline planner)");
  const task::PlanResult planned = task::OfflinePlanner(world, targets).plan();
  if (!planned.solved())
    throw Error(ErrorKind::BadInput,
                "no plan reaches the video's targets: scene " + std::to_string(planned.failed_scene) + ": " +
                    planned.reason + (planned.status == task::PlanStatus::LimitReached ? " (search limit reached)" : ""),
                {targets_file.string()});
  const task::ValidationResult checked = task::Validator(world).validate(planned.plan);
  if (!checked.ok())
    throw Error(ErrorKind::Failed, "the planner's plan fails validation: " + checked.failure->message, {targets_file.string()});
  write_text_file(work / "plan.json", task::plan_to_json(planned.plan, library));
  write_text_file(work / "plan.txt", task::plan_to_text(planned.plan, library));
  progress.done("planning rounds 1 (offline), " + std::to_string(planned.plan.steps.size()) + " steps, " +
                std::to_string(planned.expansions) + " states expanded; validator: every step holds");

  // 4. Merge: robot-level FOON units, the video as their source, each unit spanning its scene.
  if (options.no_merge) {
    std::cerr << "not merged (--no-merge); work folder " << work.string() << "\n";
    return;
  }
  task::Plan plan = planned.plan;
  if (plan.recipe.empty()) plan.recipe = recipe;
  const std::string estimator = client ? "llm " + client->settings().model : std::string("lexicon");
  const Recipe knowledge = video_recipe(world, plan, targets, scenes, video, targets_file, estimator);
  MergeReport merged;
  Store store = Store::open(global.database_path());
  store.transaction([&] { merged = store.merge(knowledge); });
  std::cerr << "merged into " << global.database_path().string() << ": "
            << (merged.source_was_known ? std::string("the video is already known, nothing added")
                                        : std::to_string(merged.units_new) + " new units of " +
                                              std::to_string(merged.units_seen) + ", " +
                                              std::to_string(merged.objects_new) + " new object nodes")
            << "\n";
  std::cout << "ingested " << video.string() << ": " << targets.scenes.size() << " scenes, " << target_count
            << " targets, " << plan.steps.size() << " plan steps, "
            << (merged.source_was_known ? "already known" : std::to_string(merged.units_new) + " new units")
            << "; work folder " << work.string() << "\n";
}

}  // namespace

void add_ingest_command(CLI::App& app, const GlobalOptions& options) {
  auto ingest = std::make_shared<IngestOptions>();
  CLI::App* command = app.add_subcommand(
      "ingest", "Turn a subtitled cooking video into targets, a validated robot plan and new knowledge");
  command->add_option("video", ingest->video, "the cooking video (any format FFmpeg reads)")->required();
  command->add_option("--env", ingest->environment, "environment JSON (e.g. data/environments/dual_ur3e.json)")
      ->required();
  command->add_option("--subtitles", ingest->subtitles, "read subtitles from this .srt/.vtt file instead of OCR");
  command->add_option("--lang", ingest->language, "OCR language: eng, jpn or auto (default auto)")
      ->check(CLI::IsMember({"auto", "eng", "jpn"}));
  command->add_option("--fps", ingest->fps, "frames sampled per second (default 2)")->check(CLI::PositiveNumber);
  command->add_option("--llm-url", ingest->llm_url, "OpenAI-compatible base URL: the LLM estimates the targets");
  command->add_option("--model", ingest->model, "the LLM's model name");
  command->add_option("--work", ingest->work, "work folder (default <video>.foonkb/)");
  command->add_option("--recipe", ingest->recipe, "recipe name of the source (default the video's file name)");
  command->add_option("--lexicon", ingest->lexicon, "lexicon JSON (default data/lexicon.json)");
  command->add_option("--library", ingest->library, "motion library JSON (default data/motion_library.json)");
  command->add_flag("--no-merge", ingest->no_merge, "write the work folder only; leave the knowledge base alone");
  command->callback([ingest, &options] { run_ingest(*ingest, options); });
}

}  // namespace foonkb::cli
