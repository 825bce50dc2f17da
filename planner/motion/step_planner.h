// StepPlanner: the motion for one plan step by one arm, in phases: a transfer (RRT-Connect, to any
// inverse-kinematics solution of any candidate pose of the motion, see motion_poses.h), a straight
// line in (approach, cut stroke, pour tilt), the grasp or release, a straight line back out, and a
// transfer to where the arm rests (home, or its carry pose while it holds something: rest_pose.h)
// so it leaves the table free for the other arm. A goal counts only if both straight lines from it
// are complete, so the transfer never ends where the step cannot go on. On success the kitchen is moved on (the object attached, placed, poured); on failure the
// reason is in robot terms and the kitchen is unchanged.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/motion/motion_poses.h"
#include "planner/motion/straight_line_planner.h"
#include "planner/motion/transfer_planner.h"
#include "planner/task/motion_library.h"
#include "planner/task/plan.h"

namespace foonkb::motion {

struct StepPlannerSettings {
  TransferSettings transfer;
  StraightLineSettings line;
  MotionPoseSettings poses;
  int max_goal_configurations = 4;   // viable goal joint vectors handed to RRT-Connect
  double place_spot_spacing = 0.03;  // of the region grid a released object's spots are taken from, metres
  bool return_home = true;           // end each step at the arm's rest (rest_pose.h)
};

using AllowedContacts = std::vector<std::pair<std::string, std::string>>;

struct MotionPhase {
  std::string name;            // transfer, approach, retreat, stroke, tilt, untilt, return
  bool straight_line = false;
  std::vector<JointVector> path;  // the acting arm's joints; starts where the previous phase ended
  AllowedContacts allowed_contacts;
  std::string attach_after;    // object the gripper closes on at the end of this phase
  bool release_after = false;  // the gripper opens at the end of this phase
};

struct StepMotion {
  int step = 0;          // 0-based index in the plan
  std::string name;      // "Pick knife (Right hand)"
  std::string motion, object, hand;
  int arm = -1;
  bool solved = false;
  bool released_into_container = false;  // a Place into a container: the object becomes content
  std::string failure;   // in robot terms; empty when solved
  std::optional<Contact> contact;
  std::vector<MotionPhase> phases;
  double planning_seconds = 0;
  double path_length() const;  // joint-space length of all phases, radians
};

class StepPlanner {
 public:
  StepPlanner(const RobotModel& robot, StepPlannerSettings settings);

  // Plans `step`, an instance of `motion`, by the manipulation the motion declares. `kitchen` is the
  // state before the step, `joints` every arm's joints; both move on when solved. `initial` is the
  // kitchen before the plan (an object is put back on its original spot first). A step without the
  // thing of a role, or naming an object without a pose, throws Error(BadInput).
  StepMotion plan(const task::Motion& motion, const task::PlanStep& step, int index, KitchenLayout& kitchen,
                  std::vector<JointVector>& joints, const KitchenLayout& initial);

  const StepPlannerSettings& settings() const { return settings_; }

 private:
  const RobotModel& robot_;
  StepPlannerSettings settings_;
};

}  // namespace foonkb::motion
