// cook: a dish the universe knows, cooked in a robot kitchen. The stages:
// 1. the task tree is retrieved from the universe with the kitchen as the kitchen: the recipes'
//    starting items whose labels (through the grounding map's synonyms) name an object of the
//    environment;
// 2. each unit is grounded: its motion to robot motions or a human step with the reason, every state
//    of its nodes to a robot attribute or ignored; a label the map cannot ground is an error naming
//    the recipe file and line the unit came from;
// 3. a robot unit's change (what its outputs have that its inputs lacked: place, contents, declared
//    attributes, of the kitchen's objects) becomes the targets of one scene. A product of an earlier
//    unit ("egg mixture": an output no kitchen object names) stands for the kitchen ingredients its
//    unit consumed, and its place and attributes are theirs; "X contains {Y}" puts each new Y in or
//    on X (FOON lists what the unit is about, not all X holds; only "empty" is exact); a value no
//    motion of the library sets ("raw") describes a start and is no target. Consecutive robot units
//    are planned together by the task planner (the Picks and Places the tree leaves out come from the
//    search), one unit at a time when that fails, and every plan is validated. A robot unit with no
//    change the robot's state can show, or that no plan reaches, becomes a human step saying why;
// 4. a human step keeps its FOON unit's text, and its change is applied to the kitchen as if done,
//    so the robot's next plan starts from there;
// 5. the script (robot actions and human steps in the tree's order) is written as JSON and text, and
//    merged into the universe in one transaction as one source of kind "plan": the robot's actions as
//    robot-level units, the human steps as the FOON units they are. The source's details keep the
//    realised units' ids and the stored plan (task::StoredPlan: kitchen, planner, the robot's actions
//    in order, and the targets when one robot segment holds them all), so `foonkb plans` lists it.
// Motion planning is not part of cook: `foonkb motion --recipe NAME` moves the stored robot actions,
// which hold from the kitchen's start as long as no human step before them changed what they touch.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/pipeline/dish_tree.h"
#include "app/pipeline/plan_delivery.h"
#include "app/pipeline/progress.h"
#include "app/pipeline/task_planners.h"
#include "planner/task/environment.h"
#include "planner/task/plan.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

struct CookRequest {
  DishQuery dish;
  std::filesystem::path environment;  // the kitchen
  std::filesystem::path out;          // the script JSON; the text form goes beside it
  std::filesystem::path library;      // empty: default_motion_library_path()
  std::filesystem::path grounding;    // empty: default_grounding_path()
  std::string planner = "offline";    // a name of task_planner_names()
  // A unit the robot cannot reach must not hold the dish up for a million states: the offline search
  // stops at 20,000 a batch (the corpus's plans need far fewer), and the unit becomes a human step.
  TaskPlannerSettings planner_settings = [] {
    TaskPlannerSettings settings;
    settings.offline.max_expansions = 20'000;
    return settings;
  }();
  bool merge = true;                  // false: write the files, leave the knowledge base alone
};

// One unit of the tree as the script does it.
struct CookStep {
  size_t unit = 0;                 // index into Universe::units
  int64_t unit_id = 0;             // the store's id
  std::string motion;              // the FOON motion label
  std::string text;                // the FOON unit: "bread sliced + plate empty -> ..."
  std::string origin;              // "0024-peanut_butter_and_jelly line 5"
  bool by_robot = false;
  std::vector<std::string> robot_motions;  // the grounding's, for a robot unit
  std::string reason;              // a human step's: why the robot does not
  std::vector<task::PlanStep> actions;     // a robot unit's plan steps
};

// One batch of the robot's units as planned: the kitchen as it stood before it and the plan.
struct RobotSegment {
  task::Environment kitchen;
  task::Plan plan;
};

struct CookReport {
  std::string recipe;              // the script's name: "cook sandwich in sandwich kitchen"
  TaskTree tree;
  std::vector<CookStep> steps;     // in the tree's order
  std::vector<RobotSegment> segments;  // the robot's plans in the tree's order, for motion planning
  size_t robot_units = 0, human_units = 0, actions = 0;
  std::vector<std::string> notes;  // one line each: targets the robot's state cannot show, inferred forms
  PlanFiles files;
  std::optional<MergeReport> merged;  // none: not merged
};

// The database at `database` is read for the tree and written only to merge. Throws Error: Usage for
// an unknown planner or strategy, NotFound for a missing database, a goal the universe lacks (naming
// the closest labels) or a tree input the kitchen lacks, BadInput for a label the grounding map
// cannot ground (naming the recipe file and line) or a malformed file, Failed when a plan does not
// hold or a file cannot be written. Nothing is merged or written when it throws.
CookReport cook(const CookRequest& request, const std::filesystem::path& database, Progress& progress);

}  // namespace foonkb::pipeline
