// PlacementSearch: initial object placements for which every step of a plan has a collision-free
// motion (the paper's method). The reachable table is discretised: for each object the plan uses,
// the slots of the region grid (region_grid.h) over its region where the arms that act on it there (pick it, pour into it,
// place or cut on it before it is first picked up) can grasp it from above. Starting from the environment's placement, the plan is motion-planned; at the
// first step without a motion the objects to blame (the one the step handles, the receiver or support
// it names, the bodies the failure names as touching) are tried in their slots, nearest their arms
// first; a slot that other movable bodies block is tried with those bodies moved to their own first
// free slots at the same time. A relocation is kept when more steps of the plan get a motion
// (first-improvement hill climbing); kept relocations accumulate, so several objects move when the
// plan needs it. Bounded by a number of motion-planning runs; deterministic for a seeded planner.
#pragma once

#include <string>
#include <vector>

#include "planner/motion/motion_planner.h"

namespace foonkb::motion {

struct PlacementSettings {
  double slot_spacing = 0.04;  // of the region grid an object's slots are taken from, metres
  int max_rounds = 60;  // full motion-planning runs
  int slots_per_object = 8;  // relocations of one blamed object tried per failing step
  int max_blockers = 2;      // bodies in the way of a slot that are moved along with the object
};

struct PlacementMove {
  std::string object;
  Eigen::Vector3d from, to;  // bottom centres
};

struct PlacementResult {
  bool found = false;
  KitchenLayout kitchen;                  // the placement found (or the last one tried)
  std::vector<PlacementMove> moves;  // objects moved from where the environment had them
  int rounds = 0;
  std::string failure;  // when not found: the step that no placement could make feasible
  std::string report;   // human-readable, one line per fact
};

class PlacementSearch {
 public:
  PlacementSearch(const MotionPlanner& planner, PlacementSettings settings);
  PlacementResult find(const task::Plan& plan) const;

 private:
  const MotionPlanner& planner_;
  PlacementSettings settings_;
};

}  // namespace foonkb::motion
