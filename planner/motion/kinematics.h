// ArmKinematics: forward and closed-form inverse kinematics of a UR-type arm (three parallel middle
// axes, spherical-offset wrist) from its DH parameters. Poses are of the flange in the arm's base
// frame. The inverse follows the published analytic method (K. P. Hawkins, "Analytic Inverse
// Kinematics for the Universal Robots UR-5/UR-10 Arms", 2013): shoulder pan from the wrist centre,
// wrist 2 from the flange height along the shoulder axis, wrist 3 from the flange axes, then the planar
// shoulder-elbow-wrist 1 triangle. Up to 8 solutions: shoulder left/right x wrist up/down x elbow up/down.
#pragma once

#include <array>

#include "planner/motion/robot_model.h"

namespace foonkb::motion {

struct InverseSolutions {
  std::array<JointVector, 8> solutions;
  int count = 0;
};

class ArmKinematics {
 public:
  explicit ArmKinematics(const DenavitHartenberg& dh);

  // Base -> flange.
  Eigen::Isometry3d forward(const JointVector& joints) const;
  // Base -> DH frame i for i = 0..6 (frame 0 is the identity, frame 6 the flange).
  void frames(const JointVector& joints, std::array<Eigen::Isometry3d, kArmJoints + 1>& out) const;

  // Every joint vector (each angle in (-pi, pi]) whose flange pose is `flange`. When wrist 2 is at its
  // singularity (flange axis parallel to the shoulder axis) wrist 1 and wrist 3 turn about the same axis
  // and only their sum is fixed: wrist 3 is then set to `singular_wrist_3` (e.g. the seed's value).
  InverseSolutions inverse(const Eigen::Isometry3d& flange, double singular_wrist_3 = 0) const;

 private:
  Eigen::Isometry3d link_transform(int joint, double angle) const;

  DenavitHartenberg dh_;
  std::array<double, kArmJoints> cos_alpha_{}, sin_alpha_{};
};

// Angle wrapped into (-pi, pi].
double wrap_angle(double angle);

}  // namespace foonkb::motion
