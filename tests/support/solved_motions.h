// The motion tests' common first step: a plan text motion-planned in a kitchen, every step required
// to get a motion (a failing step is named with its failure). Header-only: only the motion area,
// which links the motion layer, includes it.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "planner/motion/motion_planner.h"
#include "planner/task/plan.h"

namespace foonkb::test {

inline motion::PlanMotions solved_motions(const motion::RobotModel& robot, const task::MotionLibrary& library,
                                          const task::Environment& environment, const std::string& plan_text,
                                          const std::string& plan_name) {
  const task::Plan plan = task::parse_plan_text(plan_text, plan_name, library);
  const motion::MotionPlanner planner(robot, library, environment, motion::StepPlannerSettings{});
  motion::PlanMotions motions = planner.plan(plan);
  REQUIRE(motions.steps.size() == plan.steps.size());
  for (const motion::StepMotion& step : motions.steps) {
    INFO(step.name << ": " << step.failure);
    CHECK(step.solved);
  }
  REQUIRE(motions.solved());
  return motions;
}

}  // namespace foonkb::test
