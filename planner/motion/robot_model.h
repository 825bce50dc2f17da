// RobotModel: the dual-arm robot as read from data/robot/*.json. For each arm: its base pose in the
// world, the hand name plans use ("Right hand"), UR-style Denavit-Hartenberg parameters, joint limits,
// speed and acceleration limits, a capsule per link for collision, and a gripper (a box and the tool
// centre point). Loading checks every field; a bad file fails with the file and the JSON path.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace foonkb::motion {

constexpr int kArmJoints = 6;
using JointVector = Eigen::Matrix<double, kArmJoints, 1>;

// Standard DH: T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), i = 1..6.
struct DenavitHartenberg {
  std::array<double, kArmJoints> d{}, a{}, alpha{};
};

// A link's collision volume: the segment from..to, in DH frame `frame` (0 = arm base, i = after joint i,
// 6 = flange), swept by a sphere of `radius`.
struct LinkCapsule {
  std::string name;
  int frame = 0;
  Eigen::Vector3d from, to;
  double radius = 0;
};

struct Gripper {
  Eigen::Vector3d box_center;       // in the flange frame
  Eigen::Vector3d box_size;
  Eigen::Isometry3d tool_center_point = Eigen::Isometry3d::Identity();  // flange -> TCP
};

struct ArmModel {
  std::string name;          // "left"
  std::string hand;          // "Left hand", as plans and environments name it
  std::string joint_prefix;  // "left_"
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // world -> arm base frame
  DenavitHartenberg dh;
  std::array<std::string, kArmJoints> joint_names;  // without the prefix: "shoulder_pan_joint", ...
  JointVector lower, upper, max_velocity, max_acceleration;
  JointVector max_effort = JointVector::Zero();  // N m, optional in the file; only the URDF uses it
  JointVector home;  // where the arm rests before the plan and between uses, its hand empty
  // Where the TCP rests, pointing down, while the hand holds something (world frame): out in front
  // and above the table, so a long tool or a board clears the arm and what stands below. None: the
  // arm rests at home holding things too.
  std::optional<Eigen::Vector3d> carry_point;
  std::vector<LinkCapsule> links;  // from the base outwards; neighbours in this list are adjacent
  Gripper gripper;
};

struct RobotModel {
  std::string name;
  std::vector<ArmModel> arms;
  // Index of the arm whose hand is `hand` ("Right hand"); throws NotFound naming the known hands.
  int arm_for_hand(const std::string& hand) const;
};

// The joint names every UR arm has, in order.
const std::array<std::string, kArmJoints>& ur_joint_names();

RobotModel load_robot_model(const std::filesystem::path& file);
// $FOONKB_ROBOT_MODEL, else $FOONKB_DATA_DIR/robot/dual_ur3e.json, else the source tree's.
std::filesystem::path default_robot_model_path();
// `file` only names the source in errors.
RobotModel parse_robot_model(const nlohmann::json& document, const std::string& file);

}  // namespace foonkb::motion
