#include "planner/motion/rest_pose.h"

#include <algorithm>

#include "planner/motion/motion_poses.h"

namespace foonkb::motion {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kCarryYaws = 8;
}  // namespace

std::vector<JointVector> rest_joints(const Arm& arm, const JointVector& from, bool holding) {
  const ArmModel& model = arm.model();
  if (!holding || !model.carry_point) return {model.home};
  std::vector<JointVector> joints;
  for (int k = 0; k < kCarryYaws; ++k) {
    Eigen::Isometry3d carry = Eigen::Isometry3d::Identity();
    carry.linear() = top_down(k * 2 * kPi / kCarryYaws);
    carry.translation() = *model.carry_point;
    for (const JointVector& solution : arm.inverse(carry, from)) joints.push_back(solution);
  }
  std::stable_sort(joints.begin(), joints.end(),
                   [&](const JointVector& a, const JointVector& b) { return joint_distance(a, from) < joint_distance(b, from); });
  return joints;
}

JointVector starting_rest(CollisionScene& scene, int arm, bool holding) {
  const JointVector home = scene.arm(arm).model().home;
  for (const JointVector& joints : rest_joints(scene.arm(arm), home, holding))
    if (!scene.collision(arm, joints)) return joints;
  scene.set_joints(arm, home);
  return home;
}

}  // namespace foonkb::motion
