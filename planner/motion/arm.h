// Arm: one arm of the robot in the world frame: its model and kinematics, the tool centre point
// (TCP) pose for joint values, and the inverse: every joint vector within the limits that puts the
// TCP at a world pose, nearest to a seed first.
#pragma once

#include <vector>

#include "planner/motion/kinematics.h"

namespace foonkb::motion {

class Arm {
 public:
  explicit Arm(const ArmModel& model);

  const ArmModel& model() const { return model_; }
  // World pose of the TCP.
  Eigen::Isometry3d tool_pose(const JointVector& joints) const;
  // World pose of DH frame i (0 = base, 6 = flange).
  void frames(const JointVector& joints, std::array<Eigen::Isometry3d, kArmJoints + 1>& out) const;
  // Solutions within the joint limits, ordered by the largest joint change from `seed` (ties: by
  // the order of the analytic branches), so the first is the natural continuation of a motion.
  std::vector<JointVector> inverse(const Eigen::Isometry3d& tool_pose, const JointVector& seed) const;
  bool within_limits(const JointVector& joints) const;

 private:
  ArmModel model_;
  ArmKinematics kinematics_;
  Eigen::Isometry3d base_inverse_, tool_inverse_;
};

// The largest absolute joint difference (max norm), the measure of a joint-space jump.
double joint_distance(const JointVector& a, const JointVector& b);

}  // namespace foonkb::motion
