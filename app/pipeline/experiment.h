// experiment: the paper's comparison as one use case. Every recipe of a folder
// (<folder>/<recipe>/targets.json) is planned in one kitchen by three planners:
//   llm-only  - the few-shot LLM, one reply, judged by the FOON validator afterwards;
//   llm-foon  - the LLM with FOON validation and feedback, bounded rounds, no offline repair;
//   offline   - the offline A* search (deterministic: one run whatever the runs asked).
// The table (per recipe, planner and run: a complete valid plan or not, the rounds used, the
// failure causes as the validator names them; totals per planner) is written as results.md and
// results.json in the output folder, and every LLM conversation as
// transcripts/<recipe>-<planner>-<run>.json. Nothing is merged into any knowledge base.
// The requests go out in a fixed order: recipes by name, then the planners in the order above, then
// the runs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/pipeline/progress.h"
#include "planner/llm/chat_client.h"
#include "planner/llm/llm_planner.h"
#include "planner/task/offline_planner.h"

namespace foonkb::pipeline {

struct ExperimentRequest {
  std::filesystem::path environment;  // the kitchen
  std::filesystem::path recipes;      // a folder of <recipe>/targets.json
  std::filesystem::path library;      // the motion library; empty: default_motion_library_path()
  std::filesystem::path out;          // the output folder, created when missing
  llm::ChatSettings chat;             // the endpoint and model; run r sends seed chat.seed + r - 1
  int runs = 1;                       // LLM runs per recipe and planner
  int max_rounds = llm::LlmPlannerSettings{}.max_rounds;  // llm-foon: replies at most (per scene, with per_scene)
  bool per_scene = false;  // both LLM planners: one conversation per scene (llm_planner.h)
  task::PlannerSettings offline;
};

// One failed round (or the offline planner's failure), as the table names it.
struct FailureCause {
  int round = 0;       // 1-based; 0 for the offline planner
  std::string kind;    // "precondition", "unknown name", "malformed reply", "targets unmet", ...
  std::string detail;  // "Left hand must hold frying pan"
};

struct ExperimentRun {
  int run = 0;                         // 1-based
  bool complete = false;               // a plan that holds step by step and reaches every scene
  int rounds = 0;                      // LLM replies used; 0 for the offline planner
  size_t steps = 0;                    // of the plan, complete or not
  std::vector<FailureCause> causes;    // every failed round, in order
  std::string failure;                 // why not complete, in words
  std::optional<std::filesystem::path> transcript;  // relative to the output folder
};

struct ExperimentCell {
  std::string recipe, planner;
  std::vector<ExperimentRun> runs;
};

struct PlannerTotals {
  std::string planner;
  size_t runs = 0, complete = 0;
  double mean_rounds_complete = 0;  // over the complete runs; 0 when none
  std::vector<std::pair<std::string, size_t>> causes;  // failed rounds per kind, most frequent first
};

struct ExperimentReport {
  std::vector<std::string> recipes;  // by name
  std::vector<ExperimentCell> cells;  // recipe by recipe, planners in the order above
  std::vector<PlannerTotals> totals;  // planners in the order above
  std::filesystem::path markdown, json;
};

// "llm-only", "llm-foon", "offline".
const std::vector<std::string>& experiment_planner_names();

// Throws Error: Usage for missing LLM settings or runs below 1; NotFound for a missing folder or
// one without recipes; BadInput for a malformed file or a target the kitchen cannot hold (before
// any request is sent); Failed when the endpoint fails (the transcript of that run is written
// first) or a file cannot be written.
ExperimentReport run_experiment(const ExperimentRequest& request, Progress& progress);

// The report as written to results.json ("foonkb-experiment/1") and results.md.
nlohmann::json experiment_json(const ExperimentRequest& request, const ExperimentReport& report);
std::string experiment_markdown(const ExperimentRequest& request, const ExperimentReport& report);

}  // namespace foonkb::pipeline
