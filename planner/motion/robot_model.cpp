#include "planner/motion/robot_model.h"

#include <cstdlib>

#include "planner/motion/json_fields.h"
#include "src/model/error.h"
#include "src/model/input_file.h"

namespace foonkb::motion {

const std::array<std::string, kArmJoints>& ur_joint_names() {
  static const std::array<std::string, kArmJoints> names = {
      "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
      "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  return names;
}

int RobotModel::arm_for_hand(const std::string& hand) const {
  std::string known;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    if (arms[i].hand == hand) return static_cast<int>(i);
    known += (known.empty() ? "" : ", ") + arms[i].hand;
  }
  throw Error(ErrorKind::NotFound, "the robot has no arm for \"" + hand + "\" (hands: " + known + ")");
}

namespace {

std::array<double, kArmJoints> six_numbers(const JsonField& field) {
  if (field.size() != kArmJoints) field.fail("expected 6 numbers, one per joint");
  std::array<double, kArmJoints> result{};
  for (std::size_t i = 0; i < kArmJoints; ++i) result[i] = field.at(i).number();
  return result;
}

JointVector joint_vector(const JsonField& field) {
  auto values = six_numbers(field);
  return Eigen::Map<const JointVector>(values.data());
}

// The joints must be exactly the six UR joints in order, so a missing or misspelt one is named.
void read_joints(const JsonField& joints, ArmModel& arm) {
  const auto& expected = ur_joint_names();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    if (i >= joints.size()) joints.fail("missing joint \"" + expected[i] + "\" (a UR arm has 6 joints)");
    JsonField joint = joints.at(i);
    std::string name = joint.at("name").text();
    if (name != expected[i]) joint.at("name").fail("expected joint \"" + expected[i] + "\", got \"" + name + "\"");
    arm.joint_names[i] = name;
    arm.lower[i] = joint.at("lower").number();
    arm.upper[i] = joint.at("upper").number();
    if (arm.lower[i] >= arm.upper[i]) joint.fail("lower limit must be below the upper limit");
    arm.max_velocity[i] = joint.at("max_velocity").positive_number();
    arm.max_acceleration[i] = joint.at("max_acceleration").positive_number();
    if (joint.has("max_effort")) arm.max_effort[i] = joint.at("max_effort").positive_number();
  }
  if (joints.size() > kArmJoints) joints.at(kArmJoints).fail("a UR arm has 6 joints; this is a 7th");
}

void read_links(const JsonField& links, ArmModel& arm) {
  for (std::size_t i = 0; i < links.size(); ++i) {
    JsonField link = links.at(i);
    LinkCapsule capsule;
    capsule.name = link.at("name").text();
    double frame = link.at("frame").number();
    if (frame != static_cast<int>(frame) || frame < 0 || frame > kArmJoints)
      link.at("frame").fail("expected a DH frame index 0..6");
    capsule.frame = static_cast<int>(frame);
    capsule.from = link.at("from").vector3();
    capsule.to = link.at("to").vector3();
    capsule.radius = link.at("radius").positive_number();
    arm.links.push_back(capsule);
  }
  if (arm.links.empty()) links.fail("expected at least one link capsule");
}

}  // namespace

RobotModel parse_robot_model(const nlohmann::json& document, const std::string& file) {
  JsonField root{document, file, ""};
  RobotModel robot;
  robot.name = root.at("name").text();

  JsonField model = root.at("arm_model");
  ArmModel prototype;
  JsonField kinematics = model.at("kinematics");
  prototype.dh.d = six_numbers(kinematics.at("d"));
  prototype.dh.a = six_numbers(kinematics.at("a"));
  prototype.dh.alpha = six_numbers(kinematics.at("alpha"));
  read_joints(model.at("joints"), prototype);
  read_links(model.at("links"), prototype);
  JsonField gripper = model.at("gripper");
  prototype.gripper.box_center = gripper.at("box_center").vector3();
  prototype.gripper.box_size = gripper.at("box_size").vector3();
  for (int axis = 0; axis < 3; ++axis)
    if (prototype.gripper.box_size[axis] <= 0) gripper.at("box_size").fail("sizes must be positive");
  prototype.gripper.tool_center_point.translation() = gripper.at("tool_center_point").vector3();

  JsonField arms = root.at("arms");
  if (arms.size() == 0) arms.fail("expected at least one arm");
  for (std::size_t i = 0; i < arms.size(); ++i) {
    JsonField entry = arms.at(i);
    ArmModel arm = prototype;
    arm.name = entry.at("name").text();
    arm.hand = entry.at("hand").text();
    arm.joint_prefix = entry.at("joint_prefix").text();
    arm.base = entry.at("base").pose();
    arm.home = joint_vector(entry.at("home"));
    for (int j = 0; j < kArmJoints; ++j)
      if (arm.home[j] < arm.lower[j] || arm.home[j] > arm.upper[j])
        entry.at("home").at(static_cast<std::size_t>(j)).fail("outside the joint limits");
    if (entry.has("carry_point")) arm.carry_point = entry.at("carry_point").vector3();
    for (const ArmModel& other : robot.arms)
      if (other.hand == arm.hand || other.joint_prefix == arm.joint_prefix)
        entry.fail("two arms share the hand or joint prefix of arm \"" + other.name + "\"");
    robot.arms.push_back(std::move(arm));
  }
  return robot;
}

std::filesystem::path default_robot_model_path() {
  if (const char* file = std::getenv("FOONKB_ROBOT_MODEL"); file && *file) return file;
  if (const char* data = std::getenv("FOONKB_DATA_DIR"); data && *data)
    return std::filesystem::path(data) / "robot" / "dual_ur3e.json";
  return FOONKB_ROBOT_MODEL_DEFAULT;
}

RobotModel load_robot_model(const std::filesystem::path& file) {
  return parse_robot_model(read_json_file(file, "robot model"), file.string());
}

}  // namespace foonkb::motion
