// LlmTargetEstimator: target estimation by a vision LLM, as in the paper. For every scene it sends
// the paper's prompt, its words in data/prompts/targets.json: system (FOON background, role-play,
// the task, a thought process to follow, constraints, the output format)
// and user (the allowed actions, the kitchen's objects with their attributes as the scenes so far
// left them, the scene's subtitle with its neighbours, the 3x3 key-frame grid as a base64 data URL)
// with a JSON Schema for the reply (data/schemas/llm_targets.schema.json). A reply is accepted only
// when it follows the schema and names things the kitchen has and values the library declares;
// otherwise it is refused, the reason is sent back, and after `max_rounds` refusals the scene falls
// back to the offline (lexicon) estimate with a note. Every exchange goes into the transcript.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "planner/llm/chat_client.h"
#include "planner/perception/lexicon_targets.h"
#include "planner/task/motion_library.h"
#include "src/model/json_schema.h"

namespace foonkb::perception {

struct LlmEstimateSettings {
  int max_rounds = 2;                 // replies per scene before falling back to the lexicon
  bool irrelevant_scenes_too = false; // ask about scenes the lexicon marked irrelevant as well
};

class LlmTargetEstimator {
 public:
  // Everything must outlive the estimator.
  LlmTargetEstimator(llm::ChatClient& client, const task::MotionLibrary& library,
                     const task::Environment& environment, const Lexicon& lexicon,
                     LlmEstimateSettings settings = {});

  // `grid_folder` holds the scenes' grid images. `transcript` receives one entry per exchange.
  EstimatedTargets estimate(const VideoInput& scenes, const std::filesystem::path& grid_folder,
                            const std::string& recipe, nlohmann::json& transcript);

  // Checks one reply text; the targets, or Error(BadInput) with the JSON path of what is wrong.
  std::vector<task::TargetState> parse_reply(const std::string& content, bool& relevant) const;

 private:
  std::string system_prompt() const;
  std::string user_prompt(const VideoInput& scenes, size_t scene,
                          const std::vector<task::TargetState>& state_so_far) const;

  llm::ChatClient& client_;
  const task::MotionLibrary& library_;
  const task::Environment& environment_;
  const Lexicon& lexicon_;
  LlmEstimateSettings settings_;
  const JsonSchema& schema_;  // llm::schemas::llm_targets, built in
};

}  // namespace foonkb::perception
