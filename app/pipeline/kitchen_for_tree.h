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
//   from the robot file); an object that finds none in its region tries the shared region and the
//   others, then stands on a counter behind them that no hand reaches, and a note says so.
// The result is checked by loading it as an Environment.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/pipeline/dish_tree.h"
#include "app/pipeline/progress.h"
#include "planner/task/environment.h"
#include "planner/task/grounding.h"
#include "planner/task/object_geometry.h"

namespace foonkb::pipeline {

struct KitchenRequest {
  DishQuery dish;
  std::filesystem::path out;        // the environment JSON to write
  std::filesystem::path base;       // the robot's kitchen; empty: data/environments/dual_ur3e.json
  std::filesystem::path library;    // empty: default_motion_library_path()
  std::filesystem::path grounding;  // empty: default_grounding_path()
  std::filesystem::path classes;    // the object class table; empty: default_object_geometry_path()
  std::filesystem::path robot;      // where the arms stand; empty: data/robot/dual_ur3e.json
};

// Where an arm stands on the table (the robot file's arms[].base.position) and the hand it ends in.
struct ArmBase {
  std::string hand;
  double x = 0, y = 0;
};

struct GeneratedKitchen {
  task::Environment environment;
  std::vector<std::string> notes;  // one line each: added containers, objects without a spot
};

struct KitchenReport {
  TaskTree tree;
  GeneratedKitchen kitchen;
};

// The kitchen for `tree`'s leaf objects, from `base`'s regions, hands and fixtures; checked.
GeneratedKitchen kitchen_for_tree(const Universe& universe, const TaskTree& tree, const task::Environment& base,
                                  const task::MotionLibrary& library, const task::GroundingMap& grounding,
                                  const task::ObjectClassTable& classes, const std::vector<ArmBase>& bases,
                                  const std::string& name);

// The arms of a robot file (data/robot/*.json). Throws Error(BadInput) naming the file for an arm
// without a hand or a base position.
std::vector<ArmBase> arm_bases(const std::filesystem::path& robot_file);

// Retrieves the tree, lays out its kitchen and writes it to request.out. Throws Error: NotFound for
// a missing database, a goal the universe lacks or no tree, BadInput for malformed data files.
KitchenReport generate_kitchen(const KitchenRequest& request, const std::filesystem::path& database, Progress& progress);

// data/environments/dual_ur3e.json and data/robot/dual_ur3e.json, found like the other data files.
std::filesystem::path default_base_environment_path();
std::filesystem::path default_robot_path();

}  // namespace foonkb::pipeline
