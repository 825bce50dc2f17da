// Trajectory: the whole robot's joint trajectory for a planned task, time-parameterised within each
// joint's speed and acceleration limits, one segment per plan step (named after it) and inside it one
// phase per motion piece. Every joint of every arm is in every point (the idle arm holds still).
// Timing: a synchronised trapezoidal profile along the joint-space path, all joints reaching their
// waypoints together; a transfer stops at each of its (few, simplified) vertices, a straight-line
// move runs through its closely spaced waypoints in one profile.
// Timing is checked at the points themselves: no two closer than min_point_spacing (a controller
// period), and the velocity change between neighbours within each joint's acceleration limit.
// Written as a ROS trajectory_msgs/JointTrajectory message in the dictionary form ROS tools load
// (rosidl_runtime_py.set_message_fields): header with stamp 0 (start on receipt) and frame "world",
// joint_names, points with positions, velocities, empty accelerations and effort, time_from_start as
// {sec, nanosec} (ROS 2; ROS 1's {secs, nsecs} on request); all joints, or one arm's. The segments (and their phases) go to a file of their own
// beside it, since a message loader refuses keys it does not know. Also as CSV.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/motion/step_planner.h"

namespace foonkb::motion {

struct TrajectorySettings {
  double sample_period = 0.1;  // seconds between points inside a profile (waypoints are points too)
  double min_point_spacing = 0.008;  // seconds: no point closer to the one before (a controller period)
};

struct TrajectoryPhase {
  std::string name;
  std::size_t first_point = 0, last_point = 0;
  AllowedContacts allowed_contacts;
  std::string attach;   // object grasped at the phase's last point
  std::string release;  // "" | "fixed" (stands on a region/machine) | "content" (inside a container)
};

struct TrajectorySegment {
  std::string name, motion, object, hand;
  int step = 0;  // 1-based plan step
  int arm = 0;
  std::size_t first_point = 0, last_point = 0;
  std::vector<TrajectoryPhase> phases;
};

struct TrajectoryPoint {
  std::vector<double> positions, velocities;
  double time = 0;  // seconds from the start
};

struct JointTrajectory {
  std::vector<std::string> joint_names;  // prefixed: left_shoulder_pan_joint, ...
  std::vector<TrajectoryPoint> points;
  std::vector<TrajectorySegment> segments;
};

// `initial`: every arm's joints before the first step; `steps`: solved steps in plan order.
JointTrajectory build_trajectory(const RobotModel& robot, const std::vector<JointVector>& initial,
                                 const std::vector<StepMotion>& steps, const TrajectorySettings& settings);

// ROS 2 names a time's fields {sec, nanosec}; ROS 1 (Debian's python3-trajectory-msgs) {secs, nsecs}.
enum class RosVersion { Ros2, Ros1 };

// The JointTrajectory message of the joints whose names start with `joint_prefix` ("" all, "left_").
nlohmann::json trajectory_to_json(const JointTrajectory& trajectory, const std::string& joint_prefix = "",
                                  RosVersion ros = RosVersion::Ros2);
// {"segments": [...]}: each segment's step, motion, object, hand, points, times and phases.
nlohmann::json trajectory_segments_to_json(const JointTrajectory& trajectory);
// A message as trajectory_to_json writes it, either ROS version (no segments); errors name `file`
// and the JSON path.
JointTrajectory trajectory_from_json(const nlohmann::json& message, const std::string& file);
// Adds the segments of a segments document to a trajectory read from its message.
void read_trajectory_segments(const nlohmann::json& document, const std::string& file, JointTrajectory& trajectory);
// Beside X.traj.json: X.traj.segments.json, and X.traj.left.json for the arm named "left".
std::filesystem::path trajectory_segments_path(const std::filesystem::path& trajectory_file);
std::filesystem::path trajectory_arm_path(const std::filesystem::path& trajectory_file, const std::string& arm);
std::string trajectory_to_csv(const JointTrajectory& trajectory);

}  // namespace foonkb::motion
