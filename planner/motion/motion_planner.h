// MotionPlanner: motions for every step of a task plan in one kitchen. The FOON validator (planner/
// task) steps the kitchen's logical state through the plan, so names are resolved the validator's
// way and every step is known to hold before its motion is planned; the StepPlanner moves the solid
// kitchen along. Planning stops at the first step without a motion: what follows would start from a
// state the robot cannot reach.
#pragma once

#include <vector>

#include "planner/motion/step_planner.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"

namespace foonkb::motion {

struct PlanMotions {
  std::vector<JointVector> initial_joints;  // every arm, before the first step
  std::vector<StepMotion> steps;            // planned steps in order, the last one failed if !solved()
  std::size_t plan_steps = 0;
  KitchenLayout kitchen;                    // the solid kitchen after the last planned step that holds
  bool solved() const { return steps.size() == plan_steps && (steps.empty() || steps.back().solved); }
};

class MotionPlanner {
 public:
  // The library, environment and robot must outlive the planner.
  MotionPlanner(const RobotModel& robot, const task::MotionLibrary& library, const task::Environment& environment,
                StepPlannerSettings settings);

  // The solid kitchen before the plan, from the environment's geometry.
  const KitchenLayout& initial_kitchen() const { return initial_; }
  // Plans from `kitchen` (the initial one, or a rearranged one from the placement search); a thing
  // put back on a region returns to its spot in `home_spots` when that is free. A step the validator
  // rejects is Error(BadInput) with its feedback: motion planning takes valid plans only.
  PlanMotions plan(const task::Plan& plan, const KitchenLayout& kitchen, const KitchenLayout& home_spots) const;
  PlanMotions plan(const task::Plan& task_plan, const KitchenLayout& kitchen) const { return plan(task_plan, kitchen, kitchen); }
  PlanMotions plan(const task::Plan& task_plan) const { return plan(task_plan, initial_); }

  const RobotModel& robot() const { return robot_; }
  const task::MotionLibrary& library() const { return library_; }

 private:
  const RobotModel& robot_;
  const task::MotionLibrary& library_;
  const task::Environment& environment_;
  StepPlannerSettings settings_;
  KitchenLayout initial_;
};

}  // namespace foonkb::motion
