// foonkb ingest VIDEO --env ENV: a subtitled cooking video made into targets, a validated robot
// plan and robot-level FOON merged into the knowledge base (app/pipeline/ingest_video.h).
// When OCR is needed, the command first makes sure Tesseract runs single-threaded
// (importers/video/single_thread_ocr.h).
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/terminal_progress.h"
#include "app/pipeline/ingest_video.h"
#include "importers/video/single_thread_ocr.h"
#include "planner/llm/chat_client.h"

namespace foonkb::cli {

namespace {

struct IngestOptions {
  pipeline::IngestRequest request;
  std::string llm_url, model;
  bool no_merge = false, no_repair = false;
  std::string llm_mode = "recipe";
};

void run_ingest(const IngestOptions& options, const GlobalOptions& global) {
  pipeline::IngestRequest request = options.request;
  if (request.subtitles.empty()) video::restart_with_single_omp_thread();
  request.merge = !options.no_merge;
  // An LLM estimates the targets when one is named here or in the environment; --planner llm
  // plans with the same one.
  llm::ChatSettings settings{options.llm_url, options.model};
  settings.fill_from_environment();
  if (!options.llm_url.empty() || !options.model.empty() || std::getenv("FOONKB_LLM_URL")) request.target_llm = settings;
  request.planner_settings.chat = settings;
  request.planner_settings.repair = !options.no_repair;
  request.planner_settings.per_scene = options.llm_mode == "scene";

  TerminalProgress progress;
  const pipeline::IngestReport report = pipeline::ingest_video(request, global.database_path(), progress);
  if (!report.merged) {
    progress.done("not merged (--no-merge); work folder " + report.work.string());
    return;
  }
  const MergeReport& merged = *report.merged;
  progress.done("merged into " + global.database_path().string() + ": " +
                (merged.source_was_known ? std::string("the video is already known, nothing added")
                                         : std::to_string(merged.units_new) + " new units of " +
                                               std::to_string(merged.units_seen) + ", " +
                                               std::to_string(merged.objects_new) + " new object nodes"));
  std::cout << "ingested " << request.video.string() << ": " << report.scenes << " scenes, " << report.targets
            << " targets, " << report.plan_steps << " plan steps, "
            << (merged.source_was_known ? "already known" : std::to_string(merged.units_new) + " new units")
            << "; work folder " << report.work.string() << "\n";
}

}  // namespace

void add_ingest_command(CLI::App& app, const GlobalOptions& options) {
  auto ingest = std::make_shared<IngestOptions>();
  pipeline::IngestRequest& request = ingest->request;
  CLI::App* command = app.add_subcommand(
      "ingest", "Turn a subtitled cooking video into targets, a validated robot plan and new knowledge");
  command->add_option("video", request.video, "the cooking video (any format FFmpeg reads)")->required();
  command->add_option("--env", request.environment, "environment JSON (e.g. data/environments/dual_ur3e.json)")
      ->required();
  command->add_option("--subtitles", request.subtitles, "read subtitles from this .srt/.vtt file instead of OCR");
  command->add_option("--lang", request.language, "OCR language: eng, jpn or auto (default auto)")
      ->check(CLI::IsMember({"auto", "eng", "jpn"}));
  command->add_option("--fps", request.fps, "frames sampled per second (default 2)")->check(CLI::PositiveNumber);
  command->add_option("--llm-url", ingest->llm_url, "OpenAI-compatible base URL: the LLM estimates the targets");
  command->add_option("--model", ingest->model, "the LLM's model name");
  command->add_option("--planner", request.planner, "offline (default) or llm: the LLM plans the actions, "
                      "the validator's feedback bounded by --max-rounds")
      ->check(CLI::IsMember({"offline", "llm"}));
  command->add_option("--max-rounds", request.planner_settings.max_rounds, "llm planner: replies at most before the offline repair")
      ->check(CLI::Range(1, 100));
  command->add_flag("--no-repair", ingest->no_repair, "llm planner: no offline repair after the last round");
  add_llm_mode_option(*command, ingest->llm_mode);
  command->add_option("--work", request.work, "work folder (default <video>.foonkb/)");
  command->add_option("--recipe", request.recipe, "recipe name of the source (default the video's file name)");
  command->add_option("--lexicon", request.lexicon, "lexicon JSON (default data/lexicon.json)");
  command->add_option("--library", request.library, "motion library JSON (default data/motion_library.json)");
  command->add_flag("--no-merge", ingest->no_merge, "write the work folder only; leave the knowledge base alone");
  command->callback([ingest, &options] { run_ingest(*ingest, options); });
}

}  // namespace foonkb::cli
