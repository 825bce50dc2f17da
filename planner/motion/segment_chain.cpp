#include "planner/motion/segment_chain.h"

namespace foonkb::motion {

SegmentChain::SegmentChain(const RobotModel& robot, const task::MotionLibrary& library, StepPlannerSettings settings)
    : robot_(robot), library_(library), settings_(std::move(settings)) {}

PlanMotions SegmentChain::plan(const task::Environment& kitchen, const task::Plan& plan) {
  const MotionPlanner planner(robot_, library_, kitchen, settings_);
  const KitchenLayout start = left_ ? left_->carried_into(kitchen, robot_) : planner.initial_kitchen();
  if (!first_) first_ = start;
  return planner.plan(plan, start, *first_);
}

std::vector<PlanMotions> plan_segment_chain(const RobotModel& robot, const task::MotionLibrary& library,
                                            const std::vector<ChainSegment>& segments, const StepPlannerSettings& settings) {
  SegmentChain chain(robot, library, settings);
  std::vector<PlanMotions> planned;
  for (const ChainSegment& segment : segments) {
    planned.push_back(chain.plan(segment.kitchen, segment.plan));
    if (!planned.back().solved()) break;
    chain.accept(planned.back());
  }
  return planned;
}

}  // namespace foonkb::motion
