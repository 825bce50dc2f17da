// Trajectory: the whole robot's joint trajectory for a planned task, time-parameterised within each
// joint's speed and acceleration limits, one segment per plan step (named after it) and inside it one
// phase per motion piece. Every joint of every arm is in every point (the idle arm holds still).
// Timing: a synchronised trapezoidal profile along the joint-space path, all joints reaching their
// waypoints together; a transfer stops at each of its (few, simplified) vertices, a straight-line
// move runs through its closely spaced waypoints in one profile.
// Written as JSON in the ROS trajectory_msgs/JointTrajectory layout (joint_names; points with
// positions, velocities, time_from_start in seconds) plus "segments", and as CSV.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/motion/step_planner.h"

namespace foonkb::motion {

struct TrajectorySettings {
  double sample_period = 0.1;  // seconds between points inside a profile (waypoints are points too)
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

nlohmann::json trajectory_to_json(const JointTrajectory& trajectory);
JointTrajectory trajectory_from_json(const nlohmann::json& document, const std::string& file);
std::string trajectory_to_csv(const JointTrajectory& trajectory);

}  // namespace foonkb::motion
