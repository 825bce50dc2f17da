#include "planner/motion/place_spots.h"

#include <algorithm>

#include "planner/motion/arm.h"
#include "planner/motion/region_grid.h"

namespace foonkb::motion {

namespace {

bool any_target_solved(const ArmModel& model, const std::vector<LineTarget>& targets) {
  const Arm kinematics(model);
  return std::any_of(targets.begin(), targets.end(), [&](const LineTarget& target) {
    return !kinematics.inverse(target.start, model.home).empty() && !kinematics.inverse(target.end, model.home).empty();
  });
}

// `object` turned by `turn` about the vertical and standing with its bottom centre at `bottom`.
KitchenObject standing_at(const KitchenObject& object, double turn, const Eigen::Vector3d& bottom) {
  KitchenObject standing = object;
  standing.pose.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * object.pose.linear();
  standing.pose.translation() += bottom - standing.bottom();
  return standing;
}

// The quarter turns of `object`, grouped by the footprint they give it: one group for a cylinder,
// two for a box (along and across).
std::vector<std::vector<double>> turns_by_footprint(const KitchenObject& object) {
  std::vector<std::pair<Eigen::Vector2d, std::vector<double>>> groups;
  for (double turn : quarter_turns()) {
    const Eigen::Vector2d half = half_footprint(object.shape, standing_at(object, turn, object.bottom()).pose);
    auto same = std::find_if(groups.begin(), groups.end(), [&](const auto& group) { return (group.first - half).norm() < 1e-9; });
    if (same == groups.end()) groups.push_back({half, {turn}});
    else same->second.push_back(turn);
  }
  std::vector<std::vector<double>> turns;
  for (const auto& group : groups) turns.push_back(group.second);
  return turns;
}

}  // namespace

bool reaches(const RobotModel& robot, int arm, const KitchenObject& object, const Eigen::Vector3d& bottom,
             const MotionPoseSettings& poses) {
  const ArmModel& model = robot.arms[static_cast<std::size_t>(arm)];
  return any_target_solved(model, grasp_targets(standing_at(object, 0, bottom), model.base.translation(), poses));
}

bool reaches(const RobotModel& robot, int arm, const KitchenObject& held, const ReleaseSpot& spot,
             const MotionPoseSettings& poses) {
  return any_target_solved(robot.arms[static_cast<std::size_t>(arm)], place_targets(held, {spot}, poses));
}

std::vector<ReleaseSpot> place_spots(const KitchenLayout& kitchen, const KitchenLayout& initial, const KitchenRegion& region,
                                     const KitchenObject& held, const RobotModel& robot, int arm,
                                     const PlaceSpotSettings& settings, const MotionPoseSettings& poses) {
  const auto base_of = [&](int a) -> Eigen::Vector2d { return robot.arms[static_cast<std::size_t>(a)].base.translation().head<2>(); };
  const std::vector<std::vector<double>> groups = turns_by_footprint(held);
  // The turns of `turns` in which the thing's footprint at `centre` is free.
  const auto free_turns = [&](const Eigen::Vector2d& centre, const std::vector<double>& turns) {
    std::vector<double> free;
    for (double turn : turns)
      if (kitchen.footprint_free(standing_at(held, turn, held.bottom()), centre)) free.push_back(turn);
    return free;
  };
  std::vector<ReleaseSpot> spots;
  const KitchenObject* before = initial.find(held.name);
  if (before && before->place == region.name) {
    std::vector<double> turns = free_turns(before->bottom().head<2>(), quarter_turns());
    if (!turns.empty()) spots.push_back({before->bottom(), turns});
  }

  struct Candidate {
    bool shared = false;
    double distance = 0;  // largest to a working arm's base when shared, else to the acting arm's
    ReleaseSpot spot;
  };
  const double z = region.center.z() + region.size.z() / 2;
  std::vector<Candidate> grid;
  for (const std::vector<double>& group : groups) {
    const Eigen::Vector2d half = half_footprint(held.shape, standing_at(held, group.front(), held.bottom()).pose);
    for (const Eigen::Vector2d& centre : region_grid(region, half, settings.spacing)) {
      if (!clear_of_arm_bases(robot, centre, half)) continue;
      ReleaseSpot spot{Eigen::Vector3d(centre.x(), centre.y(), z), free_turns(centre, group)};
      if (spot.turns.empty() || !reaches(robot, arm, held, spot, poses)) continue;
      const KitchenObject standing = standing_at(held, spot.turns.front(), spot.bottom);
      const bool shared = std::all_of(region.arms.begin(), region.arms.end(),
                                      [&](int other) { return reaches(robot, other, standing, spot.bottom, poses); });
      double distance = (centre - base_of(arm)).norm();
      if (shared) {
        distance = 0;
        for (int other : region.arms) distance = std::max(distance, (centre - base_of(other)).norm());
      }
      grid.push_back({shared, distance, spot});
    }
  }
  std::stable_sort(grid.begin(), grid.end(), [](const Candidate& a, const Candidate& b) {
    return a.shared != b.shared ? a.shared : a.distance < b.distance;
  });
  for (std::size_t i = 0; i < grid.size() && spots.size() < settings.max_spots; ++i) spots.push_back(grid[i].spot);
  return spots;
}

}  // namespace foonkb::motion
