// The robot model as URDF, so that RViz, MoveIt and check_urdf load the robot the planner uses: a
// "world" link, per arm a fixed joint to its base at the arm's base pose, then the six revolute
// joints of its Denavit-Hartenberg chain (joint i turns about z of DH frame i-1; its link carries DH
// frame i-1 turned by the joint), a fixed "flange" (DH frame 6) and "tool0" (the tool centre point).
// Link and joint names carry the arm's joint prefix: left_shoulder_pan_joint, left_tool0, ...
// Each link capsule becomes a cylinder and two spheres, as visual and collision; the gripper a box.
// Limits: the model's position and speed limits and its max_effort.
#pragma once

#include <string>

#include "planner/motion/robot_model.h"

namespace foonkb::motion {

std::string robot_urdf(const RobotModel& robot);

}  // namespace foonkb::motion
