#include "planner/motion/kinematics.h"

#include <cmath>

namespace foonkb::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Below this |sin(wrist 2)| the wrist is treated as singular.
constexpr double kSingularWrist = 1e-10;
// acos/asin arguments within this much outside [-1, 1] are rounding, not unreachability.
constexpr double kRounding = 1e-10;

// Clamps x into [-1, 1] if it is only rounding outside; returns false when it is truly outside.
bool unit_range(double& x) {
  if (x > 1) {
    if (x > 1 + kRounding) return false;
    x = 1;
  } else if (x < -1) {
    if (x < -1 - kRounding) return false;
    x = -1;
  }
  return true;
}

}  // namespace

double wrap_angle(double angle) {
  // Most IK angles come from atan2 and are in range already; std::remainder is exact but slow, and
  // for |angle| <= pi it returns the angle itself, so the shortcut changes no result.
  if (angle > -kPi && angle <= kPi) return angle;
  angle = std::remainder(angle, 2 * kPi);  // [-pi, pi]
  return angle <= -kPi ? angle + 2 * kPi : angle;
}

ArmKinematics::ArmKinematics(const DenavitHartenberg& dh) : dh_(dh) {
  for (int i = 0; i < kArmJoints; ++i) {
    cos_alpha_[i] = std::cos(dh.alpha[i]);
    sin_alpha_[i] = std::sin(dh.alpha[i]);
    // The exact zeros of cos(pi/2) keep frames exactly orthogonal.
    if (std::abs(cos_alpha_[i]) < 1e-15) cos_alpha_[i] = 0;
    if (std::abs(sin_alpha_[i]) < 1e-15) sin_alpha_[i] = 0;
  }
}

Eigen::Isometry3d ArmKinematics::link_transform(int joint, double angle) const {
  double c = std::cos(angle), s = std::sin(angle);
  double ca = cos_alpha_[joint], sa = sin_alpha_[joint];
  Eigen::Isometry3d t;
  t.matrix() << c, -s * ca, s * sa, dh_.a[joint] * c,  //
      s, c * ca, -c * sa, dh_.a[joint] * s,            //
      0, sa, ca, dh_.d[joint],                         //
      0, 0, 0, 1;
  return t;
}

Eigen::Isometry3d ArmKinematics::forward(const JointVector& joints) const {
  Eigen::Isometry3d t = link_transform(0, joints[0]);
  for (int i = 1; i < kArmJoints; ++i) t = t * link_transform(i, joints[i]);
  return t;
}

void ArmKinematics::frames(const JointVector& joints, std::array<Eigen::Isometry3d, kArmJoints + 1>& out) const {
  out[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kArmJoints; ++i) out[i + 1] = out[i] * link_transform(i, joints[i]);
}

InverseSolutions ArmKinematics::inverse(const Eigen::Isometry3d& flange, double singular_wrist_3) const {
  InverseSolutions result;
  const Eigen::Matrix3d& rotation = flange.linear();
  const Eigen::Vector3d& p = flange.translation();
  const Eigen::Vector3d x_axis = rotation.col(0), y_axis = rotation.col(1), z_axis = rotation.col(2);
  const double a2 = dh_.a[1], a3 = dh_.a[2], d4 = dh_.d[3], d6 = dh_.d[5];

  // Shoulder pan: the wrist centre (frame 5 origin) lies at distance d4 from the base z axis's plane,
  // measured along the shoulder axis z1 = (sin q1, -cos q1, 0).
  const Eigen::Vector3d wrist_centre = p - d6 * z_axis;
  double radius = std::hypot(wrist_centre.x(), wrist_centre.y());
  if (radius < 1e-12) return result;  // wrist centre on the base axis: the pan is undetermined
  double ratio = d4 / radius;
  if (!unit_range(ratio)) return result;
  double phi = std::atan2(wrist_centre.y(), wrist_centre.x());
  double offset = std::acos(ratio);
  for (double shoulder_sign : {1.0, -1.0}) {
    double q1 = phi + shoulder_sign * offset + kPi / 2;
    double s1 = std::sin(q1), c1 = std::cos(q1);

    // Wrist 2: the flange's height along z1 is d4 + d6 cos q5.
    double cos5 = (p.x() * s1 - p.y() * c1 - d4) / d6;
    if (!unit_range(cos5)) continue;
    double magnitude5 = std::acos(cos5);
    for (double wrist_sign : {1.0, -1.0}) {
      double q5 = wrist_sign * magnitude5;
      double s5 = std::sin(q5);
      // Wrist 3: z1 seen from the flange frame is (s5 c6, -s5 s6, c5).
      double q6;
      if (std::abs(s5) < kSingularWrist) {
        q6 = singular_wrist_3;
      } else {
        q6 = std::atan2((-y_axis.x() * s1 + y_axis.y() * c1) / s5,
                        (x_axis.x() * s1 - x_axis.y() * c1) / s5);
      }

      // Planar part: frame 1 -> frame 4 = A2 A3 A4, isolated from the known joints.
      Eigen::Isometry3d frame1 = link_transform(0, q1);
      Eigen::Isometry3d frame4_to_flange = link_transform(4, q5) * link_transform(5, q6);
      Eigen::Isometry3d planar = frame1.inverse(Eigen::Isometry) * flange * frame4_to_flange.inverse(Eigen::Isometry);
      double px = planar.translation().x(), py = planar.translation().y();
      double cos3 = (px * px + py * py - a2 * a2 - a3 * a3) / (2 * a2 * a3);
      if (!unit_range(cos3)) continue;
      double magnitude3 = std::acos(cos3);
      for (double elbow_sign : {1.0, -1.0}) {
        double q3 = elbow_sign * magnitude3;
        double q2 = std::atan2(py, px) - std::atan2(a3 * std::sin(q3), a2 + a3 * std::cos(q3));
        // The planar chain's total angle q2 + q3 + q4 is the direction of x4 in frame 1.
        double q234 = std::atan2(planar.linear()(1, 0), planar.linear()(0, 0));
        double q4 = q234 - q2 - q3;
        JointVector& solution = result.solutions[result.count];
        solution << q1, q2, q3, q4, q5, q6;
        for (int j = 0; j < kArmJoints; ++j) solution[j] = wrap_angle(solution[j]);
        // Exact duplicates come from the +/- branches of an acos of 1 (a singular elbow or wrist).
        bool duplicate = false;
        for (int k = 0; k < result.count && !duplicate; ++k) duplicate = result.solutions[k] == solution;
        if (!duplicate) ++result.count;
        if (magnitude3 == 0) break;
      }
      if (magnitude5 == 0) break;
    }
    if (offset == 0) break;
  }
  return result;
}

}  // namespace foonkb::motion
