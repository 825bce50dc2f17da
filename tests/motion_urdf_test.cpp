// foonkb robot --urdf: the URDF of the two-arm set-up is the robot the planner uses. check_urdf
// (Debian's liburdfdom-tools) parses it; its joint chain, composed here from the file's own origins
// and axes, puts each tool0 where the planner's kinematics puts the tool centre point; the shipped
// data/robot/dual_ur3e.urdf is this command's output for the shipped model.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "planner/motion/arm.h"
#include "planner/motion/robot_model.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/skip.h"

using namespace foonkb;
using namespace foonkb::motion;
using test::quoted;

namespace {

struct UrdfJoint {
  std::string name, type, parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

Eigen::Vector3d three(const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}

// The joints of a URDF as this writer lays them out: one <joint ...>...</joint> a line.
std::map<std::string, UrdfJoint> joints_by_child(const std::string& urdf) {
  std::map<std::string, UrdfJoint> joints;
  const std::regex joint(R"re(<joint name="([^"]+)" type="([^"]+)"><parent link="([^"]+)"/><child link="([^"]+)"/><origin xyz="([^"]+)" rpy="([^"]+)"/>(<axis xyz="([^"]+)"/>)?)re");
  for (std::sregex_iterator it(urdf.begin(), urdf.end(), joint), end; it != end; ++it) {
    const std::smatch& m = *it;
    UrdfJoint parsed{m[1], m[2], m[3], m[4]};
    const Eigen::Vector3d rpy = three(m[6]);
    parsed.origin = Eigen::Translation3d(three(m[5])) * Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
    if (m[8].matched) parsed.axis = three(m[8]);
    joints.emplace(parsed.child, parsed);
  }
  return joints;
}

// The world pose of `link` for joint values by joint name, walking the chain up to "world".
Eigen::Isometry3d world_pose(const std::map<std::string, UrdfJoint>& joints, std::string link,
                             const std::map<std::string, double>& values) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  while (link != "world") {
    const UrdfJoint& joint = joints.at(link);
    Eigen::Isometry3d step = joint.origin;
    if (joint.type == "revolute") step = step * Eigen::AngleAxisd(values.at(joint.name), joint.axis.normalized());
    pose = step * pose;
    link = joint.parent;
  }
  return pose;
}

}  // namespace

TEST_CASE("foonkb robot --urdf: check_urdf parses it, its chains move each tool as the planner's arms do, the shipped file is current") {
  const auto folder = test::scratch_folder("motion_urdf");
  const auto file = folder / "dual_ur3e.urdf";
  const auto written = test::run_shell(quoted(test::foonkb_binary().string()) + " robot --urdf " + quoted(file.string()));
  INFO(written.output);
  REQUIRE(written.exit_code == 0);
  const std::string urdf = test::read_file(file);
  CHECK(urdf == test::read_file(test::source_file("data/robot/dual_ur3e.urdf")));

  const RobotModel robot = load_robot_model(test::robot_file());
  const auto joints = joints_by_child(urdf);
  CHECK(joints.size() == robot.arms.size() * 9);  // base, six revolute, flange, tool0
  std::mt19937 random(7);
  for (const ArmModel& model : robot.arms) {
    const Arm arm(model);
    for (int trial = 0; trial < 20; ++trial) {
      JointVector q;
      std::map<std::string, double> values;
      for (int j = 0; j < kArmJoints; ++j) {
        q[j] = std::uniform_real_distribution<double>(model.lower[j], model.upper[j])(random);
        values[model.joint_prefix + model.joint_names[j]] = q[j];
      }
      const Eigen::Isometry3d expected = arm.tool_pose(q), got = world_pose(joints, model.joint_prefix + "tool0", values);
      INFO(model.name << " trial " << trial);
      CHECK((expected.translation() - got.translation()).norm() < 1e-6);
      CHECK((expected.linear() - got.linear()).norm() < 1e-6);
    }
    const UrdfJoint& lift = joints.at(model.joint_prefix + "shoulder_lift_link");
    CHECK(lift.name == model.joint_prefix + "shoulder_lift_joint");
    CHECK_THAT(urdf, Catch::Contains("<joint name=\"" + model.joint_prefix + "shoulder_lift_joint\" type=\"revolute\""));
  }
  CHECK_THAT(urdf, Catch::Contains("velocity=\"3.14159265\" effort=\"56\"/>"));

  const auto checked = test::run_shell("check_urdf " + quoted(file.string()));
  INFO(checked.output);
  if (checked.exit_code == 127) test::skip_test("check_urdf is not installed (apt-get install liburdfdom-tools)");
  CHECK(checked.exit_code == 0);
  CHECK(test::contains(checked.output, "robot name is: dual_ur3e"));
  CHECK(test::contains(checked.output, "Successfully Parsed XML"));
  CHECK(test::contains(checked.output, "root Link: world has 2 child(ren)"));
}
