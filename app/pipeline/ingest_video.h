// ingest_video: a subtitled cooking video -> scenes -> target object nodes -> a validated robot
// plan -> robot-level FOON units merged into the knowledge base, the video as their source. Every
// stage writes its value into the work folder (<video>.foonkb/ by default): scenes.json and one
// scene_NN.jpg grid per scene, targets.json, plan.json and plan.txt, llm_transcript.json when
// an LLM estimated the targets (the LLM then also decides which scenes are relevant), and
// plan_transcript.json when the LLM planner planned the actions. The merge is one transaction; the same video ingested again is a
// known source and adds nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "app/pipeline/progress.h"
#include "app/pipeline/task_planners.h"
#include "planner/llm/chat_client.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

struct IngestRequest {
  std::filesystem::path video;
  std::filesystem::path environment;  // the kitchen
  std::filesystem::path subtitles;    // a .srt/.vtt file; empty: OCR of the burned-in subtitles
  std::string language = "auto";      // OCR: eng, jpn or auto
  double fps = 2;                     // frames sampled per second
  std::filesystem::path work;         // the work folder; empty: <video>.foonkb/
  std::string recipe;                 // the source's recipe name; empty: the video's file name
  std::filesystem::path lexicon;      // empty: default_lexicon_path()
  std::filesystem::path library;      // the motion library; empty: default_motion_library_path()
  // The LLM that estimates the targets and the scenes' relevance from the subtitles and grids;
  // none: the lexicon, offline.
  std::optional<llm::ChatSettings> target_llm;
  std::string planner = "offline";    // a name of task_planner_names()
  TaskPlannerSettings planner_settings;
  bool merge = true;                  // false: fill the work folder, leave the knowledge base alone
};

struct IngestReport {
  std::filesystem::path work;         // the work folder
  std::string recipe;
  size_t scenes = 0;                  // scenes of the targets
  size_t targets = 0;                 // target object states over all scenes
  size_t plan_steps = 0;
  std::optional<MergeReport> merged;  // none: not merged
};

// The database at `database` is opened only to merge. Throws Error: NotFound or BadInput for a
// missing, broken or truncated video or subtitle file, BadInput when no scene is relevant, no
// target could be estimated or no plan reaches the targets, Usage for missing LLM settings,
// Failed when the plan does not hold, the endpoint fails or the LLM planner finds no plan within
// its rounds (its transcript written, nothing merged).
IngestReport ingest_video(const IngestRequest& request, const std::filesystem::path& database, Progress& progress);

}  // namespace foonkb::pipeline
