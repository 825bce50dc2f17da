// Motions for a robot's plans done in turn in one kitchen with other agents' changes between them
// (the robot segments of a cook script around its human steps). Each plan starts from the solid
// kitchen the previous one left, carried into the kitchen its own environment describes
// (KitchenLayout::carried_into); a thing put back on a region returns to its spot in the first
// kitchen when that is free.
#pragma once

#include <optional>
#include <vector>

#include "planner/motion/motion_planner.h"

namespace foonkb::motion {

// The chain one segment at a time, for a caller that re-plans a segment whose motion fails: `plan`
// tries a segment, `accept` makes what it left the start of the next. The robot and the library
// must outlive it.
class SegmentChain {
 public:
  SegmentChain(const RobotModel& robot, const task::MotionLibrary& library, StepPlannerSettings settings);

  // Motions for `plan` in `kitchen` (the logical kitchen before it), from the solid kitchen the
  // accepted segments left, carried into `kitchen`; the first kitchen planned gives the home spots.
  // Error(BadInput) for a plan that does not hold in its kitchen.
  PlanMotions plan(const task::Environment& kitchen, const task::Plan& plan);
  // `motions` (solved, from plan()) happened: the next segment starts from the kitchen they left.
  void accept(const PlanMotions& motions) { left_ = motions.kitchen; }

 private:
  const RobotModel& robot_;
  const task::MotionLibrary& library_;
  StepPlannerSettings settings_;
  std::optional<KitchenLayout> first_, left_;  // the first kitchen; the one the last accepted segment left
};

struct ChainSegment {
  const task::Environment& kitchen;  // the logical kitchen before the segment
  const task::Plan& plan;
};

// One PlanMotions per segment planned, in order, the last one unsolved if the chain stopped: it
// stops at the first segment without a motion for every step, since what follows would start from
// a kitchen the robot cannot reach. Error(BadInput) for a plan that does not hold in its kitchen.
std::vector<PlanMotions> plan_segment_chain(const RobotModel& robot, const task::MotionLibrary& library,
                                            const std::vector<ChainSegment>& segments, const StepPlannerSettings& settings);

}  // namespace foonkb::motion
