#include "planner/motion/place_spots.h"

#include <algorithm>

#include "planner/motion/arm.h"
#include "planner/motion/region_grid.h"

namespace foonkb::motion {

bool reaches(const RobotModel& robot, int arm, const KitchenObject& object, const Eigen::Vector3d& bottom, bool held,
             const MotionPoseSettings& poses) {
  const ArmModel& model = robot.arms[static_cast<std::size_t>(arm)];
  const Arm kinematics(model);
  std::vector<LineTarget> targets;
  if (held) {
    targets = place_targets(object, {bottom}, poses);
  } else {
    KitchenObject standing = object;
    standing.pose.translation() += bottom - object.bottom();
    targets = grasp_targets(standing, model.base.translation(), poses);
  }
  return std::any_of(targets.begin(), targets.end(), [&](const LineTarget& target) {
    return !kinematics.inverse(target.start, model.home).empty() && !kinematics.inverse(target.end, model.home).empty();
  });
}

std::vector<Eigen::Vector3d> place_spots(const KitchenLayout& kitchen, const KitchenLayout& initial, const KitchenRegion& region,
                                         const KitchenObject& held, const RobotModel& robot, int arm,
                                         const PlaceSpotSettings& settings, const MotionPoseSettings& poses) {
  const Eigen::Vector2d base = robot.arms[static_cast<std::size_t>(arm)].base.translation().head<2>();
  auto comfortable = [&](const Eigen::Vector2d& centre, const Eigen::Vector2d& arm_base) {
    const double distance = (centre - arm_base).norm();
    return distance >= settings.nearest && distance <= settings.farthest;
  };
  auto free = [&](const Eigen::Vector2d& centre) { return kitchen.footprint_free(held, centre); };
  std::vector<Eigen::Vector3d> spots;
  const KitchenObject* before = initial.find(held.name);
  if (before && before->place == region.name && free(before->bottom().head<2>())) spots.push_back(before->bottom());

  struct Candidate {
    bool comfortable = false;
    long arms_sharing = 0;
    double distance = 0;
    Eigen::Vector3d bottom;
  };
  const double z = region.center.z() + region.size.z() / 2;
  std::vector<Candidate> grid;
  for (const Eigen::Vector2d& centre : region_grid(region, half_footprint(held.shape, held.pose), settings.spacing)) {
    if (!free(centre)) continue;
    const Eigen::Vector3d bottom(centre.x(), centre.y(), z);
    if (!reaches(robot, arm, held, bottom, true, poses)) continue;
    const long sharing = std::count_if(robot.arms.begin(), robot.arms.end(), [&](const ArmModel& other) {
      return comfortable(centre, other.base.translation().head<2>());
    });
    grid.push_back({comfortable(centre, base), sharing, (centre - base).norm(), bottom});
  }
  std::stable_sort(grid.begin(), grid.end(), [](const Candidate& a, const Candidate& b) {
    if (a.comfortable != b.comfortable) return a.comfortable;
    return a.arms_sharing != b.arms_sharing ? a.arms_sharing > b.arms_sharing : a.distance < b.distance;
  });
  for (std::size_t i = 0; i < grid.size() && spots.size() < settings.max_spots; ++i) spots.push_back(grid[i].bottom);
  return spots;
}

}  // namespace foonkb::motion
