#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "planner/motion/kinematics.h"
#include "tests/support/project_files.h"

using namespace foonkb::motion;

namespace {

RobotModel robot() { return load_robot_model(foonkb::test::robot_file()); }

JointVector joints(double q1, double q2, double q3, double q4, double q5, double q6) {
  JointVector q;
  q << q1, q2, q3, q4, q5, q6;
  return q;
}

double angle_distance(const JointVector& a, const JointVector& b) {
  double worst = 0;
  for (int i = 0; i < kArmJoints; ++i) worst = std::max(worst, std::abs(wrap_angle(a[i] - b[i])));
  return worst;
}

double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(), (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST_CASE("UR3e forward kinematics matches the published zero and upright poses") {
  ArmKinematics kinematics(robot().arms[0].dh);
  // Zero pose (UR's DH figure): arm stretched along -x, flange at (a2 + a3, -(d4 + d6), d1 - d5).
  Eigen::Isometry3d zero = kinematics.forward(JointVector::Zero());
  CHECK(zero.translation().isApprox(Eigen::Vector3d(-0.45675, -0.22315, 0.0665), 1e-12));
  CHECK(zero.linear().col(2).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  // Upright (q2 = q4 = -pi/2): flange at (0, -(d4 + d6), d1 - a2 - a3 + d5), pointing along -y.
  Eigen::Isometry3d upright = kinematics.forward(joints(0, -kPi / 2, 0, -kPi / 2, 0, 0));
  CHECK((upright.translation() - Eigen::Vector3d(0, -0.22315, 0.69395)).norm() < 1e-12);
  CHECK(upright.linear().col(2).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  // Frames: the elbow (frame 2) of the upright arm sits a2 above the shoulder.
  std::array<Eigen::Isometry3d, kArmJoints + 1> frames;
  kinematics.frames(joints(0, -kPi / 2, 0, -kPi / 2, 0, 0), frames);
  CHECK((frames[2].translation() - Eigen::Vector3d(0, 0, 0.15185 + 0.24355)).norm() < 1e-12);
  CHECK(pose_error(frames[6], upright) < 1e-15);
}

TEST_CASE("inverse kinematics round trip over 10,000 random configurations") {
  ArmKinematics kinematics(robot().arms[0].dh);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int total_solutions = 0, worst_missing = 0;
  double worst_error = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    JointVector original;
    for (int j = 0; j < kArmJoints; ++j) original[j] = angle(random);
    Eigen::Isometry3d pose = kinematics.forward(original);
    InverseSolutions inverse = kinematics.inverse(pose, original[5]);
    bool found = false;
    for (int k = 0; k < inverse.count; ++k) {
      worst_error = std::max(worst_error, pose_error(kinematics.forward(inverse.solutions[k]), pose));
      found = found || angle_distance(inverse.solutions[k], original) < 1e-6;
    }
    if (!found) ++worst_missing;
    total_solutions += inverse.count;
  }
  CHECK(worst_error < 1e-9);
  CHECK(worst_missing == 0);
  CHECK(total_solutions > 10000 * 6);  // most random poses have all 8 solutions
}

TEST_CASE("inverse kinematics at the singular wrist keeps the pose and uses the given wrist 3") {
  ArmKinematics kinematics(robot().arms[0].dh);
  JointVector original = joints(0.3, -1.2, 1.1, -0.7, 0.0, 0.4);
  Eigen::Isometry3d pose = kinematics.forward(original);
  InverseSolutions inverse = kinematics.inverse(pose, 0.4);
  REQUIRE(inverse.count >= 2);
  bool found = false;
  for (int k = 0; k < inverse.count; ++k) {
    CHECK(pose_error(kinematics.forward(inverse.solutions[k]), pose) < 1e-9);
    found = found || angle_distance(inverse.solutions[k], original) < 1e-6;
  }
  CHECK(found);
}

TEST_CASE("a pose out of reach has no inverse solution") {
  ArmKinematics kinematics(robot().arms[0].dh);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0.9, 0.0, 0.2);
  CHECK(kinematics.inverse(far).count == 0);
}
