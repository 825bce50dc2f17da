#include "planner/motion/region_grid.h"

namespace foonkb::motion {

Eigen::Vector2d half_footprint(const Shape& shape, const Eigen::Isometry3d& pose) {
  if (shape.kind != Shape::Kind::Box) return {shape.radius, shape.radius};
  const Eigen::Matrix2d turn = pose.linear().topLeftCorner<2, 2>().cwiseAbs();
  return turn * (shape.size.head<2>() / 2);
}

bool clear_of_arm_bases(const RobotModel& robot, const Eigen::Vector2d& centre, const Eigen::Vector2d& half) {
  constexpr double kBaseClearance = 0.12;
  for (const ArmModel& arm : robot.arms) {
    const Eigen::Vector2d outside = ((centre - arm.base.translation().head<2>()).cwiseAbs() - half).cwiseMax(0.0);
    if (outside.norm() < kBaseClearance) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> region_grid(const KitchenRegion& region, const Eigen::Vector2d& half, double spacing) {
  const Eigen::Vector2d low = region.center.head<2>() - region.size.head<2>() / 2 + half;
  const Eigen::Vector2d high = region.center.head<2>() + region.size.head<2>() / 2 - half;
  std::vector<Eigen::Vector2d> centres;
  // Stepped by adding, the far edge with a little slack: a footprint that exactly fits still counts.
  for (double y = low.y(); y <= high.y() + 1e-9; y += spacing)
    for (double x = low.x(); x <= high.x() + 1e-9; x += spacing) centres.emplace_back(x, y);
  return centres;
}

}  // namespace foonkb::motion
