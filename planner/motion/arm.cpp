#include "planner/motion/arm.h"

#include <algorithm>

namespace foonkb::motion {

double joint_distance(const JointVector& a, const JointVector& b) { return (a - b).cwiseAbs().maxCoeff(); }

Arm::Arm(const ArmModel& model)
    : model_(model),
      kinematics_(model.dh),
      base_inverse_(model.base.inverse(Eigen::Isometry)),
      tool_inverse_(model.gripper.tool_center_point.inverse(Eigen::Isometry)) {}

Eigen::Isometry3d Arm::tool_pose(const JointVector& joints) const {
  return model_.base * kinematics_.forward(joints) * model_.gripper.tool_center_point;
}

void Arm::frames(const JointVector& joints, std::array<Eigen::Isometry3d, kArmJoints + 1>& out) const {
  kinematics_.frames(joints, out);
  for (auto& frame : out) frame = model_.base * frame;
}

bool Arm::within_limits(const JointVector& joints) const {
  return (joints.array() >= model_.lower.array()).all() && (joints.array() <= model_.upper.array()).all();
}

std::vector<JointVector> Arm::inverse(const Eigen::Isometry3d& tool_pose, const JointVector& seed) const {
  Eigen::Isometry3d flange = base_inverse_ * tool_pose * tool_inverse_;
  InverseSolutions found = kinematics_.inverse(flange, seed[5]);
  std::vector<JointVector> result;
  for (int i = 0; i < found.count; ++i)
    if (within_limits(found.solutions[i])) result.push_back(found.solutions[i]);
  std::stable_sort(result.begin(), result.end(), [&](const JointVector& a, const JointVector& b) {
    return joint_distance(a, seed) < joint_distance(b, seed);
  });
  return result;
}

}  // namespace foonkb::motion
