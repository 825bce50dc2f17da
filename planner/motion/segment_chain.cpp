#include "planner/motion/segment_chain.h"

#include <optional>

namespace foonkb::motion {

std::vector<PlanMotions> plan_segment_chain(const RobotModel& robot, const task::MotionLibrary& library,
                                            const std::vector<ChainSegment>& segments, const StepPlannerSettings& settings) {
  std::vector<PlanMotions> chain;
  std::optional<KitchenLayout> first, left;  // the first kitchen; the one the last segment left
  for (const ChainSegment& segment : segments) {
    const MotionPlanner planner(robot, library, segment.kitchen, settings);
    const KitchenLayout start = left ? left->carried_into(segment.kitchen, robot) : planner.initial_kitchen();
    if (!first) first = start;
    chain.push_back(planner.plan(segment.plan, start, *first));
    if (!chain.back().solved()) break;
    left = chain.back().kitchen;
  }
  return chain;
}

}  // namespace foonkb::motion
