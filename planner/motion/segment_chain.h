// Motions for a robot's plans done in turn in one kitchen with other agents' changes between them
// (the robot segments of a cook script around its human steps). Each plan starts from the solid
// kitchen the previous one left, carried into the kitchen its own environment describes
// (KitchenLayout::carried_into); a thing put back on a region returns to its spot in the first
// kitchen when that is free. The chain stops at the first segment without a motion for every step:
// what follows would start from a kitchen the robot cannot reach.
#pragma once

#include <vector>

#include "planner/motion/motion_planner.h"

namespace foonkb::motion {

struct ChainSegment {
  const task::Environment& kitchen;  // the logical kitchen before the segment
  const task::Plan& plan;
};

// One PlanMotions per segment planned, in order, the last one unsolved if the chain stopped.
// Error(BadInput) for a plan that does not hold in its kitchen.
std::vector<PlanMotions> plan_segment_chain(const RobotModel& robot, const task::MotionLibrary& library,
                                            const std::vector<ChainSegment>& segments, const StepPlannerSettings& settings);

}  // namespace foonkb::motion
