// What every use case does with the plan a planner found: check every step, turn the plan into
// robot-level FOON, write the plan files and merge the recipe into the knowledge base. The files
// are written under temporary names first, the merge is committed, then they are renamed: a failed
// write leaves nothing merged.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>

#include "planner/task/plan.h"
#include "planner/task/robot_foon.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"
#include "src/model/foon.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

struct PlanFiles {
  std::filesystem::path json, text;
  // `json` and its text form beside it: plan.json -> plan.txt (plan -> plan.txt).
  static PlanFiles beside(const std::filesystem::path& json);
};

struct DeliveredPlan {
  Recipe recipe;                      // the robot-level FOON
  std::optional<MergeReport> merged;  // none: not merged
};

// The plan's recipe name is the targets' one when the planner left it empty. `describe_source`,
// when given, rewrites the recipe's source (a video ingest records the video). The database is
// opened only to merge, and not at all when `database` is none.
// Throws Error(Failed) naming the targets file when a step does not hold; nothing is then written.
DeliveredPlan deliver_plan(const task::World& world, const task::Targets& targets, task::Plan plan,
                           const task::PlanProvenance& provenance, const PlanFiles& files,
                           const std::optional<std::filesystem::path>& database,
                           const std::function<void(Source&)>& describe_source = {});

}  // namespace foonkb::pipeline
