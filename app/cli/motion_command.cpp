// foonkb motion: plans the robot motions of a task plan (a file, or the steps a stored recipe keeps
// in the knowledge base) in a kitchen (dual UR3e), prints one line a
// step (motion, arm, planning time, path length, or the failure in robot terms), and writes the
// trajectory (a ROS JointTrajectory message, its segments beside it, on request one message per arm,
// optionally CSV) only when every step has a motion. --find-placement first searches initial object placements that make every step feasible.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <ompl/util/RandomNumbers.h>

#include "planner/motion/motion_planner.h"
#include "planner/motion/placement_search.h"
#include "planner/motion/trajectory.h"
#include "planner/task/plan.h"
#include "planner/task/stored_plan.h"
#include "app/cli/command.h"
#include "app/pipeline/stored_plans.h"
#include "app/pipeline/work_files.h"
#include "src/model/error.h"

namespace foonkb::cli {

namespace {

struct MotionOptions {
  std::string environment, plan, recipe, out, csv, robot, library;
  unsigned seed = 1;
  double time_limit = 2.0;
  double min_point_spacing = motion::TrajectorySettings{}.min_point_spacing;
  bool find_placement = false, per_arm = false;
  int ros = 2;
};

void print_steps(const motion::PlanMotions& motions, const task::Plan& plan) {
  for (const motion::StepMotion& step : motions.steps) {
    const std::string& arm = motions.steps.empty() ? "" : step.hand;
    std::printf("step %2d  %-34s %-11s %8.1f ms  ", step.step + 1, (step.motion + " " + step.object).c_str(), arm.c_str(),
                step.planning_seconds * 1000);
    if (step.solved)
      std::printf("path %6.2f rad\n", step.path_length());
    else
      std::printf("FAILED: %s\n", step.failure.c_str());
  }
  for (std::size_t i = motions.steps.size(); i < plan.steps.size(); ++i)
    std::printf("step %2zu  %-34s not planned (an earlier step has no motion)\n", i + 1, plan.steps[i].motion.c_str());
}

// The plan file, or the stored plan of the recipe (the one planned in this kitchen when there is one).
task::Plan load_plan(const MotionOptions& options, const task::MotionLibrary& library,
                     const task::Environment& environment, const std::filesystem::path& database) {
  if (options.plan.empty() == options.recipe.empty())
    throw Error(ErrorKind::Usage, "motion: exactly one of --plan FILE and --recipe NAME is required");
  if (!options.plan.empty()) return task::read_plan(options.plan, library);
  const std::string kitchen = task::kitchen_hash(environment);
  const task::StoredPlan stored = pipeline::find_stored_plan(database, options.recipe, kitchen);
  std::printf("stored plan of %s: %zu steps, planned in kitchen %s (%s)\n", stored.recipe.c_str(), stored.steps,
              stored.kitchen.c_str(), stored.planner.c_str());
  if (stored.kitchen_hash != kitchen)
    std::printf("note: %s is not the kitchen the plan was made for\n", environment.file.c_str());
  return stored.read_plan(library);
}

void run(const MotionOptions& options, const GlobalOptions& global) {
  ompl::RNG::setSeed(options.seed == 0 ? 1 : options.seed);
  auto library = task::MotionLibrary::load(options.library.empty() ? task::default_motion_library_path() : std::filesystem::path(options.library));
  auto environment = task::Environment::load(options.environment, library);
  motion::RobotModel robot = motion::load_robot_model(options.robot);
  task::Plan plan = load_plan(options, library, environment, global.database_path());

  motion::StepPlannerSettings settings;
  settings.transfer.seed = options.seed;
  settings.transfer.time_limit_seconds = options.time_limit;
  motion::MotionPlanner planner(robot, library, environment, settings);

  motion::KitchenLayout kitchen = planner.initial_kitchen();
  if (options.find_placement) {
    motion::PlacementSearch search(planner, motion::PlacementSettings{});
    motion::PlacementResult placement = search.find(plan);
    std::printf("%s", placement.report.c_str());
    if (!placement.found) throw Error(ErrorKind::Failed, "no placement makes every step feasible: " + placement.failure);
    kitchen = placement.kitchen;
  }

  motion::PlanMotions motions = planner.plan(plan, kitchen);
  print_steps(motions, plan);
  if (!motions.solved()) {
    std::size_t solved = motions.steps.size() - (motions.steps.empty() || motions.steps.back().solved ? 0 : 1);
    throw Error(ErrorKind::Failed, std::to_string(plan.steps.size() - solved) + " of " + std::to_string(plan.steps.size()) +
                                       " steps have no motion; nothing written");
  }
  motion::TrajectorySettings timing;
  timing.min_point_spacing = options.min_point_spacing;
  motion::JointTrajectory trajectory = motion::build_trajectory(robot, motions.initial_joints, motions.steps, timing);
  double total = 0;
  for (const auto& step : motions.steps) total += step.planning_seconds;
  std::printf("%zu steps planned in %.1f ms; trajectory %.1f s, %zu points\n", motions.steps.size(), total * 1000,
              trajectory.points.empty() ? 0.0 : trajectory.points.back().time, trajectory.points.size());
  auto write_json = [](const std::filesystem::path& file, const nlohmann::json& document) {
    pipeline::write_text_file(file, document.dump(1) + "\n");
    std::printf("wrote %s\n", file.string().c_str());
  };
  const motion::RosVersion ros = options.ros == 1 ? motion::RosVersion::Ros1 : motion::RosVersion::Ros2;
  if (!options.out.empty()) {
    write_json(options.out, motion::trajectory_to_json(trajectory, "", ros));
    write_json(motion::trajectory_segments_path(options.out), motion::trajectory_segments_to_json(trajectory));
    if (options.per_arm)
      for (const motion::ArmModel& arm : robot.arms)
        write_json(motion::trajectory_arm_path(options.out, arm.name), motion::trajectory_to_json(trajectory, arm.joint_prefix, ros));
  }
  if (!options.csv.empty()) {
    pipeline::write_text_file(options.csv, motion::trajectory_to_csv(trajectory));
    std::printf("wrote %s\n", options.csv.c_str());
  }
}

}  // namespace

void add_motion_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<MotionOptions>();
  options->robot = motion::default_robot_model_path().string();
  CLI::App* command = app.add_subcommand("motion", helper_summary("motion"));
  command->add_option("--env", options->environment, "environment (kitchen) JSON file")->required();
  CLI::Option* plan = command->add_option("--plan", options->plan, "task plan, JSON or text form");
  command->add_option("--recipe", options->recipe, "a stored recipe whose plan the knowledge base keeps (see foonkb plans)")
      ->excludes(plan);
  CLI::Option* out = command->add_option(
      "--out", options->out, "trajectory to write: a ROS JointTrajectory message X.json, its segments in X.segments.json");
  command->add_flag("--per-arm", options->per_arm, "also one JointTrajectory message per arm, X.left.json and X.right.json")
      ->needs(out);
  command->add_option("--ros", options->ros, "ROS version of the messages: 2 (time as {sec, nanosec}) or 1 ({secs, nsecs})")
      ->capture_default_str()
      ->check(CLI::IsMember({1, 2}))
      ->needs(out);
  command->add_option("--min-point-spacing", options->min_point_spacing,
                      "seconds: no trajectory point closer to the one before (a controller period)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--csv", options->csv, "trajectory CSV to write");
  command->add_option("--seed", options->seed, "random seed of the sampling planner (same seed, same output)")->capture_default_str();
  command->add_option("--time-limit", options->time_limit, "seconds per RRT-Connect query")->capture_default_str()->check(CLI::PositiveNumber);
  command->add_option("--robot", options->robot, "robot model JSON")->capture_default_str();
  command->add_option("--library", options->library, "motion library JSON (default data/motion_library.json)");
  command->add_flag("--find-placement", options->find_placement,
                    "search initial object placements for which every step has a collision-free motion");
  command->callback([options, &global] { run(*options, global); });
}

}  // namespace foonkb::cli
