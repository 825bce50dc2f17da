// plan_and_merge: a recipe's targets planned in a kitchen by the chosen task planner, every step
// checked, the plan written (JSON and its text form beside it) and merged into the knowledge base
// as robot-level FOON. The targets come from a file or from a recipe the knowledge base keeps a plan
// of (stored_plans.h), which re-plans that recipe in the request's kitchen as a source of its own.
// A plan merged before for the same kitchen is a known source and adds nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "app/pipeline/plan_delivery.h"
#include "app/pipeline/progress.h"
#include "app/pipeline/task_planners.h"
#include "planner/task/task_planner.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

struct PlanRequest {
  std::filesystem::path environment;  // the kitchen
  std::filesystem::path targets;      // scenes and their target object states, or:
  std::string recipe;                 // a stored recipe whose targets are re-planned; exactly one of the two
  std::filesystem::path out;          // the plan JSON; the text form goes beside it
  std::filesystem::path library;      // the motion library; empty: default_motion_library_path()
  std::string planner = "offline";    // a name of task_planner_names()
  TaskPlannerSettings planner_settings;
  std::filesystem::path transcript;   // where a planner's transcript goes; empty: beside `out`
  bool merge = true;                  // false: write the files, leave the knowledge base alone
};

struct PlanReport {
  std::string recipe;                // the targets' recipe
  std::string targets_file;          // as the targets name themselves in errors
  task::PlannerOutcome outcome;      // the plan and how it got there
  PlanFiles files;                   // written when the outcome is solved
  std::optional<std::filesystem::path> transcript;  // written whenever the planner kept one
  std::optional<MergeReport> merged;                // none: not merged
};

// The database at `database` is read for a stored recipe and written only to merge, so a run that
// fails creates none. When the planner finds no plan the report says why (outcome.status,
// outcome.failure) and only the transcript is written. Throws Error: Usage for an unknown planner,
// missing LLM settings, or not exactly one of targets and recipe; NotFound for an unknown recipe;
// BadInput for a malformed file or a stored recipe without targets; Failed when the plan does not
// hold or a file cannot be written.
PlanReport plan_and_merge(const PlanRequest& request, const std::filesystem::path& database, Progress& progress);

}  // namespace foonkb::pipeline
