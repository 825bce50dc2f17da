#include "planner/motion/motion_planner.h"

#include <variant>

#include "planner/motion/rest_pose.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/error.h"

namespace foonkb::motion {

MotionPlanner::MotionPlanner(const RobotModel& robot, const task::MotionLibrary& library,
                             const task::Environment& environment, StepPlannerSettings settings)
    : robot_(robot),
      library_(library),
      environment_(environment),
      settings_(settings),
      initial_(KitchenLayout::from_environment(environment, robot)) {
  // Every hand of the kitchen needs an arm.
  for (const task::Hand& hand : environment.hands) robot.arm_for_hand(hand.name);
}

PlanMotions MotionPlanner::plan(const task::Plan& plan, const KitchenLayout& start, const KitchenLayout& home_spots) const {
  task::World logic(library_, environment_);
  task::Validator validator(logic);
  task::WorldState state = logic.initial_state();

  PlanMotions result;
  result.plan_steps = plan.steps.size();
  // Every arm at rest: at home, or at its carry pose when it starts out holding something.
  std::vector<JointVector> joints;
  {
    CollisionScene scene(robot_);
    start.fill_scene(scene, robot_);
    for (int arm = 0; arm < scene.arm_count(); ++arm) joints.push_back(starting_rest(scene, arm, scene.held(arm).has_value()));
  }
  result.initial_joints = joints;
  KitchenLayout kitchen = start;
  StepPlanner planner(robot_, settings_);

  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    auto resolved = validator.resolve(plan.steps[i], i);
    if (auto* failure = std::get_if<task::StepFailure>(&resolved))
      throw Error(ErrorKind::BadInput, "the plan does not hold in this kitchen: " + task::feedback_text(*failure),
                  Location{environment_.file, plan.steps[i].line, "", static_cast<int>(i)});
    const task::Action action = std::get<task::Action>(resolved);
    if (auto failure = validator.step(state, action, i))
      throw Error(ErrorKind::BadInput, "the plan does not hold in this kitchen: " + task::feedback_text(*failure),
                  Location{environment_.file, plan.steps[i].line, "", static_cast<int>(i)});
    // The validator's spelling of every name, so the solid kitchen finds them.
    task::PlanStep step = validator.to_step(action);
    step.line = plan.steps[i].line;
    StepMotion motion = planner.plan(library_.motions()[action.motion], step, static_cast<int>(i), kitchen, joints, home_spots);
    result.steps.push_back(motion);
    if (!motion.solved) break;
    // The logical state is the authority on where things are; the solid kitchen must agree.
    for (KitchenObject& object : kitchen.objects) {
      auto id = logic.find(object.name);
      if (!id) continue;
      const std::string& place = logic.name(logic.place(state, *id));
      if (place != object.place)
        throw Error(ErrorKind::Failed, "internal: after step " + std::to_string(i + 1) + " the motion planner has " +
                                           object.name + " at " + object.place + ", the validator at " + place);
    }
  }
  result.kitchen = std::move(kitchen);
  return result;
}

}  // namespace foonkb::motion
