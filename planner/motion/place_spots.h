// Where a thing can stand on a region for the robot: one reach test and one choice of free spot,
// shared by the step planner (the spots a Place onto a region tries) and the placement search (the
// slots it moves an object to), so that a spot one of them takes the other takes too. Spots lie on
// the region grid (region_grid.h); free means clear of the footprints of the other fixed bodies as
// the kitchen stands at that step (KitchenLayout::footprint_free); reachable means the UR3e's
// closed-form inverse kinematics has a solution for a top-down pose at the spot and at its approach
// above it. Deterministic: grid order, then fixed keys.
#pragma once

#include <vector>

#include "planner/motion/motion_poses.h"

namespace foonkb::motion {

// Whether arm `arm` can take `object` from above with its bottom centre at `bottom`: grasp it there,
// or, when `held` (its grasp is the one the arm has now), put it down there.
bool reaches(const RobotModel& robot, int arm, const KitchenObject& object, const Eigen::Vector3d& bottom, bool held,
             const MotionPoseSettings& poses = {});

struct PlaceSpotSettings {
  double spacing = 0.03;    // of the region grid, metres
  std::size_t max_spots = 6;
  // Placing distances from an arm's base the arm moves most freely at: spots within them come
  // first, and an arm counts as sharing a spot (a thing put down on a shared region is usually
  // handed over) when the spot lies within them from its base.
  double nearest = 0.2, farthest = 0.45;
};

// Bottom centres on `region` where arm `arm`, holding `held`, can put it down in `kitchen`: its spot
// in `initial` when that is on the region and free, then free spots the arm reaches, best first:
// within the arm's comfortable distances before beyond them, then shared by more arms, then nearest
// the arm's base. At most `settings.max_spots`; empty when the region has no free, reachable spot.
std::vector<Eigen::Vector3d> place_spots(const KitchenLayout& kitchen, const KitchenLayout& initial, const KitchenRegion& region,
                                         const KitchenObject& held, const RobotModel& robot, int arm,
                                         const PlaceSpotSettings& settings = {}, const MotionPoseSettings& poses = {});

}  // namespace foonkb::motion
