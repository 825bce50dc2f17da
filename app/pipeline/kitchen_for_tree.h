// kitchen_for_tree: a robot kitchen for a dish nobody wrote one for. The dish's task tree is
// retrieved from the universe (the kitchen: the FOON recipes' starting items, foon_recipe_starts), and
// the tree's leaf objects (what it takes from the kitchen) are laid out in the robot's storage regions
// of a base environment (by default the shipped dual-UR3e kitchen), whose regions, hands and fixtures
// (the objects standing on a region every hand reaches: stove, cutting board) are kept:
// - an object is named by its label's canonical form in the grounding map (the synonyms meet), and
//   takes its type, use and geometry from the object class table, its form from the forms table;
// - ingredients go to the storage region of the first hand, containers and tools to that of the last
//   (the shipped kitchen's convention), machines to the shared region; a leaf's "in [X]", "on [X]"
//   or a container's "contains {…}" put it inside that container instead;
// - a liquid, powder, granular or paste leaf with no container gets a container of its own
//   ("water container"), since a hand cannot grasp it;
// - status values come from the grounded states; a leaf already cut is laid out as one graspable
//   portion (status none), since the library picks only whole things;
// - positions: the first free spot of the region, scanned in centimetre steps, with 4 cm (half the
//   gripper's width) between footprints, inside the region's box, 0.25-0.45 m from the base of an
//   arm whose hand works in the region and no footprint within 12 cm of any arm's base (the bases
//   from the robot model), that leaves a spot there for the largest other thing at home in the
//   region (the region its kind goes to, also for what starts in a container or on a machine;
//   machines are not carried), so that it can be put down there while cooking; an object that finds
//   none in its region, or would leave less of the region free than KitchenSettings::free_share,
//   tries the shared region and the others, then stands on a counter behind them that no hand
//   reaches, and a note says so;
// - reach: each thing standing on a region gets the hands whose arm reaches it there by the motion
//   layer's test (motion::reaches: a top grasp the inverse kinematics solves) as its reached_by,
//   where fewer hands reach the spot than work in the region (an end of the Workspace).
// The result is checked by loading it as an Environment.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/pipeline/dish_tree.h"
#include "app/pipeline/progress.h"
#include "planner/motion/robot_model.h"
#include "planner/task/environment.h"
#include "planner/task/grounding.h"
#include "planner/task/object_geometry.h"

namespace foonkb::pipeline {

struct KitchenSettings {
  // Of each region's area, the share the laid-out objects leave free (footprints with their gaps
  // counted), so that there is room to put things down while cooking: a thing that would fill it
  // goes to the next region, as one that finds no spot does.
  double free_share = 0.3;
};

struct KitchenRequest {
  DishQuery dish;
  std::filesystem::path out;        // the environment JSON to write
  std::filesystem::path base;       // the robot's kitchen; empty: data/environments/dual_ur3e.json
  std::filesystem::path library;    // empty: default_motion_library_path()
  std::filesystem::path grounding;  // empty: default_grounding_path()
  std::filesystem::path classes;    // the object class table; empty: default_object_geometry_path()
  std::filesystem::path robot;      // the robot model; empty: motion::default_robot_model_path()
  KitchenSettings settings;
};

struct GeneratedKitchen {
  task::Environment environment;
  std::vector<std::string> notes;  // one line each: added containers, objects without a spot
};

struct KitchenReport {
  TaskTree tree;
  GeneratedKitchen kitchen;
};

// The kitchen for `tree`'s leaf objects, from `base`'s regions, hands and fixtures, with the arms of
// `robot`; checked.
GeneratedKitchen kitchen_for_tree(const Universe& universe, const TaskTree& tree, const task::Environment& base,
                                  const task::MotionLibrary& library, const task::GroundingMap& grounding,
                                  const task::ObjectClassTable& classes, const motion::RobotModel& robot,
                                  const std::string& name, const KitchenSettings& settings = {});

// Retrieves the tree, lays out its kitchen and writes it to request.out. Throws Error: NotFound for
// a missing database, a goal the universe lacks or no tree, BadInput for malformed data files.
KitchenReport generate_kitchen(const KitchenRequest& request, const std::filesystem::path& database, Progress& progress);

// data/environments/dual_ur3e.json, found like the other data files.
std::filesystem::path default_base_environment_path();

}  // namespace foonkb::pipeline
