// The room an object takes on a region and the spots it can take there: one footprint rule and one
// grid, shared by the kitchen's default slots, the step planner's place spots and the placement
// search, so that an object has the same bounds whoever asks.
#pragma once

#include <vector>

#include "planner/motion/kitchen_layout.h"

namespace foonkb::motion {

// Half extents of the axis-aligned rectangle an object's shape covers on the table at `pose`: a box
// as its pose turns it about the vertical, a cylinder (upright) its radius.
Eigen::Vector2d half_footprint(const Shape& shape, const Eigen::Isometry3d& pose);

// Whether a footprint of half extents `half` centred at `centre` keeps clear of every arm's base: by
// 12 cm, the base link's radius (6.5 cm) and room for the shoulder turning over it.
bool clear_of_arm_bases(const RobotModel& robot, const Eigen::Vector2d& centre, const Eigen::Vector2d& half);

// Candidate centres, `spacing` apart, for a footprint of half extents `half` lying wholly on the
// region's top face: row by row from the region's low corner (y, then x ascending). Empty when the
// footprint is larger than the region.
std::vector<Eigen::Vector2d> region_grid(const KitchenRegion& region, const Eigen::Vector2d& half, double spacing);

}  // namespace foonkb::motion
