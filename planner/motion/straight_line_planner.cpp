#include "planner/motion/straight_line_planner.h"

#include <cmath>
#include <cstdio>

namespace foonkb::motion {

Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = (1 - t) * a.translation() + t * b.translation();
  Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  pose.linear() = qa.slerp(t, qb).toRotationMatrix();
  return pose;
}

std::optional<Contact> segment_collision(CollisionScene& scene, int arm, const JointVector& a, const JointVector& b,
                                         double resolution) {
  int steps = std::max(1, static_cast<int>(std::ceil(joint_distance(a, b) / resolution)));
  for (int k = 1; k <= steps; ++k) {
    double t = static_cast<double>(k) / steps;
    if (auto contact = scene.collision(arm, a + t * (b - a))) return contact;
  }
  return std::nullopt;
}

StraightLinePlanner::StraightLinePlanner(CollisionScene& scene, int arm, StraightLineSettings settings)
    : scene_(scene), arm_(arm), settings_(settings) {}

StraightLineResult StraightLinePlanner::plan(const JointVector& start, const Eigen::Isometry3d& goal_tool_pose) {
  const Arm& arm = scene_.arm(arm_);
  const Eigen::Isometry3d from = arm.tool_pose(start);
  double distance = (goal_tool_pose.translation() - from.translation()).norm();
  double angle = Eigen::AngleAxisd(from.linear().transpose() * goal_tool_pose.linear()).angle();
  int steps = std::max({1, static_cast<int>(std::ceil(distance / settings_.position_step)),
                        static_cast<int>(std::ceil(angle / settings_.rotation_step))});

  StraightLineResult result;
  result.path.push_back(start);
  auto stop = [&](int reached, const std::string& why) {
    result.fraction = static_cast<double>(reached) / steps;
    char percent[32];
    std::snprintf(percent, sizeof percent, "%.0f%%", 100 * result.fraction);
    result.failure = "straight-line move of " + arm.model().hand + " reached only " + percent + " of its length (" + why + ")";
    scene_.set_joints(arm_, start);
    return result;
  };
  if (auto contact = scene_.collision(arm_, start)) {
    result.contact = contact;
    return stop(0, "start in collision: " + contact->describe() + " touch");
  }
  for (int k = 1; k <= steps; ++k) {
    const JointVector& previous = result.path.back();
    std::vector<JointVector> solutions = arm.inverse(interpolate_pose(from, goal_tool_pose, double(k) / steps), previous);
    if (solutions.empty()) return stop(k - 1, "no IK solution beyond it");
    const JointVector& next = solutions.front();
    if (joint_distance(next, previous) > settings_.max_joint_jump) return stop(k - 1, "joint-space jump at a singularity");
    if (auto contact = segment_collision(scene_, arm_, previous, next, settings_.collision_resolution)) {
      result.contact = contact;
      return stop(k - 1, contact->describe() + " would touch");
    }
    result.path.push_back(next);
  }
  result.fraction = 1;
  scene_.set_joints(arm_, start);
  return result;
}

}  // namespace foonkb::motion
