// PlacementSearch: initial object placements for which every step of a plan has a collision-free
// motion (the paper's method). The reachable table is discretised: for each object the plan handles,
// the slots of a grid over its region where its footprint fits and the arms that handle it can
// grasp it from above. Starting from the environment's placement, the plan is motion-planned; at the
// first step without a motion the object to blame (the one the step handles, else the object the
// failure names as touching) moves to its next untried slot, nearest its arm first, and planning
// runs again, until every step has a motion or the slots run out.
#pragma once

#include <string>
#include <vector>

#include "planner/motion/motion_planner.h"

namespace foonkb::motion {

struct PlacementSettings {
  double grid = 0.04;   // slot spacing, metres
  int max_rounds = 60;  // full motion-planning runs
};

struct PlacementMove {
  std::string object;
  Eigen::Vector3d from, to;  // bottom centres
};

struct PlacementResult {
  bool found = false;
  Kitchen kitchen;                  // the placement found (or the last one tried)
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
