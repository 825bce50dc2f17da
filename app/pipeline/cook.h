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
// 4. each robot segment is motion-planned as soon as it is planned and validated, from the solid
//    kitchen the segment before left (motion::SegmentChain). A step without a motion is fed back to
//    the task planner as a refusal (task::MotionRefusal: that hand cannot do that motion with that
//    thing there), and the segment is re-planned, validated and moved again, `motion_rounds` times
//    at most. When no round moves every step, the units before the one whose step failed are
//    planned anew, that one alone, and when it fails again it becomes a human step ("no motion:
//    ..."), its change applied as a human step's; then the units after it. A kitchen without
//    geometry gets no motion planning (a note says so).
// 5. a human step keeps its FOON unit's text, and its change is applied to the kitchen as if done,
//    so the robot's next plan starts from there;
// 6. the script (robot actions and human steps in the tree's order) is written as JSON and text, and
//    merged into the universe in one transaction as one source of kind "plan": the robot's actions as
//    robot-level units, the human steps as the FOON units they are. The source's details keep the
//    realised units' ids and the stored plan (task::StoredPlan: kitchen, planner, the robot's actions
//    in order, and the targets when one robot segment holds them all), so `foonkb plans` lists it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/pipeline/dish_tree.h"
#include "app/pipeline/plan_delivery.h"
#include "app/pipeline/progress.h"
#include "app/pipeline/task_planners.h"
#include "planner/motion/step_planner.h"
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
  bool motion = true;                 // false: plan no motion (--no-motion)
  std::filesystem::path robot;        // empty: motion::default_robot_model_path()
  // Re-plans of a segment at the task level after a step without a motion, before its unit goes
  // to a human: each round adds one refusal, and three cover a hand, the other hand and a handover.
  int motion_rounds = 3;
  motion::StepPlannerSettings motion_settings;
};

// The motion of one robot action, as cook planned it.
struct ActionMotion {
  bool planned = false;  // false: motion planning did not run (--no-motion, no geometry)
  bool solved = false;
  std::string failure;   // the motion layer's, when planned and not solved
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
  std::vector<ActionMotion> motions;       // one per action
  bool for_lack_of_motion = false;         // a human step because no round found a motion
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
  bool motion_planned = false;     // motion planning ran (a robot, a kitchen with geometry)
  size_t moved_actions = 0;        // robot actions with a motion
  size_t no_motion_units = 0;      // units handed to a human for lack of a motion
  size_t motion_rounds = 0;        // task-level re-plans after a motion failure, all segments
  std::vector<std::string> fed_back;  // each motion failure fed back to the task planner, in order
  double motion_seconds = 0;       // spent in motion planning
  std::vector<std::string> notes;  // one line each: targets the robot's state cannot show, inferred forms
  PlanFiles files;
  std::optional<MergeReport> merged;  // none: not merged
};

// The database at `database` is read for the tree and written only to merge. Throws Error: Usage for
// an unknown planner or strategy, NotFound for a missing database, a goal the universe lacks (naming
// the closest labels) or a tree input the kitchen lacks, BadInput for a label the grounding map
// cannot ground (naming the recipe file and line), a malformed file or robot model, Failed when a plan does not
// hold or a file cannot be written. Nothing is merged or written when it throws.
CookReport cook(const CookRequest& request, const std::filesystem::path& database, Progress& progress);

// "motion: 12 of 14 actions moved; re-planning rounds: 2; units handed to a human for lack of a motion: 1".
std::string motion_summary(const CookReport& report);

}  // namespace foonkb::pipeline
