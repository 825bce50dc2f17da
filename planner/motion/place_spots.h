// Where a thing can stand on a region for the robot: one reach test and one choice of free spot,
// shared by the step planner (the spots a Place onto a region tries), the placement search (the
// slots it moves an object to) and the kitchen generator (the hands that reach a thing where it
// stands), so that a spot one of them takes the others take too. Spots lie on the region grid
// (region_grid.h); free means clear of the footprints of the other fixed bodies as the kitchen stands
// at that step (KitchenLayout::footprint_free) with the thing in a quarter turn, and clear of the
// arms' bases (region_grid.h); reachable means the UR3e's closed-form inverse kinematics has a
// solution for a top-down pose at the spot and at its approach above it. Deterministic: grid order,
// then fixed keys.
#pragma once

#include <vector>

#include "planner/motion/motion_poses.h"

namespace foonkb::motion {

// Whether arm `arm` can grasp `object` from above, standing (turned as it is) with its bottom centre
// at `bottom`.
bool reaches(const RobotModel& robot, int arm, const KitchenObject& object, const Eigen::Vector3d& bottom,
             const MotionPoseSettings& poses = {});
// Whether arm `arm`, holding `held` at the grasp it has now, can put it down at `spot` in one of the
// spot's turns.
bool reaches(const RobotModel& robot, int arm, const KitchenObject& held, const ReleaseSpot& spot,
             const MotionPoseSettings& poses = {});

struct PlaceSpotSettings {
  double spacing = 0.03;  // of the region grid, metres
  std::size_t max_spots = 6;
};

// Spots on `region` where arm `arm`, holding `held`, can put it down in `kitchen`, each with the
// quarter turns in which the thing's footprint is free there: its spot in `initial` when that is on
// the region and free, then free spots the arm reaches, best first. Shared spots come first: those
// where every arm working the region (KitchenRegion::arms) can grasp the thing, since the task
// planner takes a thing put down on a region to be within reach of every hand working it; of them,
// the ones most evenly between those arms first (the smaller largest distance to their bases). Then
// the spots only some of them reach, nearest the acting arm's base first. At most
// `settings.max_spots`; empty when the region has no free, reachable spot.
std::vector<ReleaseSpot> place_spots(const KitchenLayout& kitchen, const KitchenLayout& initial, const KitchenRegion& region,
                                     const KitchenObject& held, const RobotModel& robot, int arm,
                                     const PlaceSpotSettings& settings = {}, const MotionPoseSettings& poses = {});

}  // namespace foonkb::motion
