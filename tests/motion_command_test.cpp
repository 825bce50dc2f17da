// foonkb motion through the binary: the gyudon plan gets a motion for every step, the trajectory it
// writes is re-checked collision-free by an independent replay (scene rebuilt from the files, every
// point and every interpolated segment), within the UR3e limits, byte-identical for the same seed;
// the salads get a motion for every step; failures are named in robot terms, bad input names its file
// and field, and nothing is written; the placement search moves several objects when needed; a stored
// plan read from the knowledge base (--recipe) moves as its plan file does.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "planner/motion/kitchen_layout.h"
#include "planner/motion/trajectory.h"
#include "planner/task/motion_library.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::motion;
using nlohmann::json;
using test::quoted;
using test::read_file;
using test::read_json;
using test::write_file;

namespace {

const std::string kEnvironment = test::environment_file().string();
const std::string kRobot = test::robot_file().string();
const std::string kGyudonPlan = test::source_file("tests/support/motion_gyudon_plan.txt").string();

using Run = test::CommandResult;

Run run_motion(const std::string& arguments) {
  return test::run_shell(quoted(test::foonkb_binary().string()) + " motion " + arguments);
}

std::filesystem::path scratch(const std::string& name) { return test::scratch_path("motion/" + name); }

// The shipped kitchen with its Left storage moved to `center` and resized to `size`.
json kitchen_with_left_storage(const std::vector<double>& center, const std::vector<double>& size) {
  json environment = read_json(kEnvironment);
  json& left_storage = environment["regions"][0];
  REQUIRE(left_storage["name"] == "Left storage");
  left_storage["center"] = center;
  left_storage["size"] = size;
  return environment;
}
// The largest joint change between two trajectory points.
double joint_step(const std::vector<double>& a, const std::vector<double>& b) {
  double largest = 0;
  for (std::size_t j = 0; j < a.size(); ++j) largest = std::max(largest, std::abs(a[j] - b[j]));
  return largest;
}

// An independent pass over a written trajectory: a fresh scene from the environment and robot files,
// every point and every segment between consecutive points (every `resolution` radians) checked for
// contacts of every body of both arms, with each phase's allowed contacts, grasps and releases
// replayed from the file. Returns the contacts found, as text.
std::vector<std::string> replay_contacts(const std::string& environment_file, const JointTrajectory& trajectory,
                                         double resolution) {
  RobotModel robot = load_robot_model(kRobot);
  task::MotionLibrary library = task::MotionLibrary::load(task::default_motion_library_path());
  task::Environment environment = task::Environment::load(environment_file, library);
  KitchenLayout kitchen = KitchenLayout::from_environment(environment, robot);
  CollisionScene scene(robot);
  kitchen.fill_scene(scene, robot);

  auto set_point = [&](const std::vector<double>& positions) {
    for (int a = 0; a < scene.arm_count(); ++a) {
      JointVector joints;
      for (int j = 0; j < kArmJoints; ++j) joints[j] = positions[a * kArmJoints + j];
      scene.set_joints(a, joints);
    }
  };
  std::vector<std::string> found;
  auto check = [&](const std::string& where) {
    for (const Contact& contact : scene.all_contacts()) found.push_back(where + ": " + contact.describe());
  };

  for (const TrajectorySegment& segment : trajectory.segments) {
    const int arm = robot.arm_for_hand(segment.hand);
    for (const TrajectoryPhase& phase : segment.phases) {
      scene.clear_allowed_contacts();
      for (const auto& [first, second] : phase.allowed_contacts) scene.allow_contact(first, second);
      const std::string where = segment.name + " / " + phase.name;
      set_point(trajectory.points[phase.first_point].positions);
      check(where + " point " + std::to_string(phase.first_point));
      for (std::size_t p = phase.first_point + 1; p <= phase.last_point; ++p) {
        const auto& from = trajectory.points[p - 1].positions;
        const auto& to = trajectory.points[p].positions;
        const int steps = std::max(1, static_cast<int>(std::ceil(joint_step(from, to) / resolution)));
        for (int s = 1; s <= steps; ++s) {
          std::vector<double> between(from.size());
          for (std::size_t j = 0; j < from.size(); ++j) between[j] = from[j] + (to[j] - from[j]) * s / steps;
          set_point(between);
          check(where + " point " + std::to_string(p) + (s < steps ? " (between)" : ""));
        }
      }
      const Eigen::Isometry3d tool = scene.arm(arm).tool_pose(scene.joints(arm));
      if (!phase.attach.empty()) {
        KitchenObject* object = kitchen.find(phase.attach);
        REQUIRE(object != nullptr);
        object->tool_to_object = tool.inverse(Eigen::Isometry) * object->pose;
        scene.attach(arm, object->name, object->shape, object->tool_to_object);
      }
      if (!phase.release.empty()) {
        std::optional<std::string> released = scene.detach_to_fixed(arm);
        REQUIRE(released);
        KitchenObject* object = kitchen.find(*released);
        kitchen.move(object->name, tool * object->tool_to_object);
        if (phase.release == "content") {
          // It went into the container it stands in; contents are no bodies of their own.
          scene.remove_fixed(object->name);
          for (const KitchenObject& container : kitchen.objects)
            if (container.kind == task::EntityKind::Container && container.name != object->name && kitchen.is_fixed_body(container) &&
                (container.pose.translation().head<2>() - object->pose.translation().head<2>()).norm() < 0.02)
              kitchen.put_inside(object->name, container.name);
        }
      }
    }
  }
  return found;
}

int count_lines_with(const std::string& text, const std::string& part) {
  int count = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) count += line.find(part) != std::string::npos ? 1 : 0;
  return count;
}

}  // namespace

TEST_CASE("motion command: every gyudon step gets a motion, the trajectory replays collision-free within the limits") {
  const std::string kitchen = kEnvironment;  // the shipped kitchen, every object in it
  const std::filesystem::path out = scratch("gyudon.traj.json"), csv = scratch("gyudon.csv");
  std::filesystem::remove(out);
  std::filesystem::remove(csv);
  Run run = run_motion("--env " + quoted(kitchen) + " --plan " + quoted(kGyudonPlan) + " --out " + quoted(out.string()) +
                       " --csv " + quoted(csv.string()) + " --seed 1 --time-limit 2");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  CHECK(count_lines_with(run.output, " rad") == 31);  // one line a step with its path length
  CHECK(count_lines_with(run.output, "FAILED") == 0);
  CHECK_THAT(run.output, Catch::Contains("step 31  Pour frying pan") && Catch::Contains("Left hand"));

  JointTrajectory trajectory = trajectory_from_json(read_json(out.string()), out.string());
  read_trajectory_segments(read_json(trajectory_segments_path(out)), trajectory_segments_path(out).string(), trajectory);
  // The ROS JointTrajectory message: 12 prefixed joints, every point with all of them.
  REQUIRE(trajectory.joint_names.size() == 12);
  CHECK(trajectory.joint_names.front() == "left_shoulder_pan_joint");
  CHECK(trajectory.joint_names.back() == "right_wrist_3_joint");
  // One segment per plan step, named after it, in order and back to back.
  REQUIRE(trajectory.segments.size() == 31);
  CHECK(trajectory.segments[0].name == "step 1: Pick frying pan (Right hand)");
  CHECK(trajectory.segments[30].name == "step 31: Pour frying pan (Left hand)");
  for (std::size_t s = 1; s < trajectory.segments.size(); ++s)
    CHECK(trajectory.segments[s].first_point == trajectory.segments[s - 1].last_point);

  // Differentiating the output: time runs forward, no two points closer than the 8 ms controller
  // period, no joint beyond its limits of position and speed, nor of acceleration measured as the
  // velocity change between neighbouring points, nor of speed measured as the position change.
  RobotModel robot = load_robot_model(kRobot);
  auto limit = [&](std::size_t j, const JointVector ArmModel::*field) {
    return (robot.arms[j / kArmJoints].*field)[static_cast<int>(j % kArmJoints)];
  };
  double worst_speed = 0, worst_acceleration = 0, worst_position_speed = 0, closest = INFINITY;
  for (std::size_t p = 0; p < trajectory.points.size(); ++p) {
    const TrajectoryPoint& point = trajectory.points[p];
    REQUIRE(point.positions.size() == 12);
    const TrajectoryPoint* before = p > 0 ? &trajectory.points[p - 1] : nullptr;
    if (before) closest = std::min(closest, point.time - before->time);
    for (std::size_t j = 0; j < 12; ++j) {
      CHECK(point.positions[j] >= limit(j, &ArmModel::lower) - 1e-9);
      CHECK(point.positions[j] <= limit(j, &ArmModel::upper) + 1e-9);
      worst_speed = std::max(worst_speed, std::abs(point.velocities[j]) / limit(j, &ArmModel::max_velocity));
      if (!before) continue;
      const double dt = point.time - before->time;
      worst_acceleration = std::max(worst_acceleration, std::abs(point.velocities[j] - before->velocities[j]) / dt /
                                                            limit(j, &ArmModel::max_acceleration));
      worst_position_speed = std::max(worst_position_speed, std::abs(point.positions[j] - before->positions[j]) / dt /
                                                                limit(j, &ArmModel::max_velocity));
    }
  }
  CHECK(closest >= 0.008 - 1e-9);
  CHECK(worst_position_speed <= 1 + 1e-6);
  CHECK(worst_speed <= 1 + 1e-9);
  CHECK(worst_acceleration <= 1 + 1e-6);  // nanosecond rounding of the times
  // The last point rests.
  for (double velocity : trajectory.points.back().velocities) CHECK(velocity == 0);

  // The independent re-check: every waypoint and every interpolated segment is collision-free.
  std::vector<std::string> contacts = replay_contacts(kitchen, trajectory, 0.01);
  for (std::size_t i = 0; i < contacts.size() && i < 10; ++i) UNSCOPED_INFO(contacts[i]);
  CHECK(contacts.empty());

  // CSV: a header and one row a point, the segment named in each.
  std::string text = read_file(csv);
  CHECK(text.rfind("segment,phase,time_from_start,left_shoulder_pan_joint", 0) == 0);
  CHECK(std::count(text.begin(), text.end(), '\n') == static_cast<long>(trajectory.points.size()) + 1);
  CHECK(count_lines_with(text, "\"step 11: Pour cutting board (Left hand)\",tilt") > 0);

  SECTION("the same seed gives byte-identical output") {
    const std::filesystem::path again = scratch("gyudon.again.traj.json"), again_csv = scratch("gyudon.again.csv");
    Run second = run_motion("--env " + quoted(kitchen) + " --plan " + quoted(kGyudonPlan) + " --out " +
                            quoted(again.string()) + " --csv " + quoted(again_csv.string()) + " --seed 1 --time-limit 2");
    REQUIRE(second.exit_code == 0);
    CHECK(read_file(again) == read_file(out));
    CHECK(read_file(again_csv) == read_file(csv));
  }
}

TEST_CASE("motion command: the salads get a motion for every step in the shipped kitchen") {
  // onion_salad as foonkb plan writes it; tomato_salad with the sauce cup handed over (see the plan file).
  for (const char* recipe : {"onion_salad", "tomato_salad"}) {
    const std::string plan = test::source_file(std::string("tests/support/motion_") + recipe + "_plan.txt").string();
    Run run = run_motion("--env " + quoted(kEnvironment) + " --plan " + quoted(plan) + " --seed 1");
    INFO(recipe << "\n" << run.output);
    CHECK(run.exit_code == 0);
    CHECK(count_lines_with(run.output, "FAILED") == 0);
  }
}

TEST_CASE("motion command: a step without a motion is named in robot terms, exit 4, nothing written, placement search fixes it") {
  // The onion out in the far corner of an enlarged Left storage, beyond the left arm's reach.
  json environment = kitchen_with_left_storage({-0.55, 0.4, 0.005}, {0.4, 0.8, 0.01});
  test::object_named(environment, "onion")["position"] = {-0.7, 0.75, 0.01};
  const std::filesystem::path kitchen = scratch("far_onion.json"), plan = scratch("pick_onion.plan.txt"),
                              out = scratch("far_onion.traj.json");
  write_file(kitchen, environment.dump(1));
  write_file(plan, "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | cutting board\n");
  std::filesystem::remove(out);
  Run run = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()) + " --out " +
                       quoted(out.string()));
  INFO(run.output);
  CHECK(run.exit_code == 4);
  CHECK_THAT(run.output, Catch::Contains("FAILED: no IK solution for the grasp pose of onion at [-0.700, 0.750], 0.75 m from the arm's base (Left hand)"));
  CHECK_THAT(run.output, Catch::Contains("not planned (an earlier step has no motion)"));
  CHECK_THAT(run.output, Catch::Contains("2 of 2 steps have no motion; nothing written"));
  CHECK_FALSE(std::filesystem::exists(out));

  SECTION("--find-placement moves the onion within the arm's reach, then every step has a motion") {
    Run placed = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()) + " --out " +
                            quoted(out.string()) + " --find-placement");
    INFO(placed.output);
    CHECK(placed.exit_code == 0);
    CHECK_THAT(placed.output, Catch::Contains("placement search: every step has a motion") &&
                                  Catch::Contains("moved onion from [-0.700, 0.750, 0.010] to "));
    CHECK_THAT(placed.output, Catch::Contains("step  2  Place onion"));
    CHECK(std::filesystem::exists(out));
  }
}

TEST_CASE("motion command: --find-placement moves two objects together when both block the plan") {
  // Onion and tomato both out in the far corner of an enlarged Left storage, beyond the left arm.
  json environment = kitchen_with_left_storage({-0.55, 0.4, 0.005}, {0.4, 0.8, 0.01});
  test::object_named(environment, "onion")["position"] = {-0.7, 0.75, 0.01};
  test::object_named(environment, "tomato")["position"] = {-0.7, 0.62, 0.01};
  const std::filesystem::path kitchen = scratch("far_onion_and_tomato.json"), plan = scratch("onion_and_tomato.plan.txt"),
                              out = scratch("onion_and_tomato.traj.json"), again = scratch("onion_and_tomato.again.traj.json");
  write_file(kitchen, environment.dump(1));
  write_file(plan,
             "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | cutting board\n"
             "Pick | tomato | Left hand | Left storage\nPlace | tomato | Left hand | Workspace\n");
  std::filesystem::remove(out);
  Run unplaced = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()));
  INFO(unplaced.output);
  CHECK(unplaced.exit_code == 4);

  Run placed = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()) + " --out " +
                          quoted(out.string()) + " --find-placement");
  INFO(placed.output);
  CHECK(placed.exit_code == 0);
  CHECK_THAT(placed.output, Catch::Contains("placement search: every step has a motion") &&
                                Catch::Contains("moved onion from [-0.700, 0.750, 0.010] to ") &&
                                Catch::Contains("moved tomato from [-0.700, 0.620, 0.010] to "));
  CHECK_THAT(placed.output, Catch::Contains("step  4  Place tomato"));
  REQUIRE(std::filesystem::exists(out));

  // Deterministic: the same seed finds the same placement and writes the same trajectory.
  Run second = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()) + " --out " +
                          quoted(again.string()) + " --find-placement");
  REQUIRE(second.exit_code == 0);
  CHECK(read_file(again) == read_file(out));
}

TEST_CASE("motion command: --find-placement moves a body out of the way so the object can take its slot") {
  // The Left storage cut down to a strip: its part within the left arm's reach is taken by the meat
  // tray and the rice bowl; the onion stands at the far end, out of reach.
  json environment = kitchen_with_left_storage({-0.45, 0.55, 0.005}, {0.2, 0.5, 0.01});
  test::object_named(environment, "onion")["position"] = {-0.45, 0.74, 0.01};
  test::object_named(environment, "meat tray")["position"] = {-0.45, 0.37, 0.01};
  test::object_named(environment, "rice bowl")["position"] = {-0.45, 0.55, 0.01};
  // The rest stands aside, off the strip.
  test::object_named(environment, "tomato")["position"] = {-0.68, 0.3, 0.01};
  test::object_named(environment, "sauce cup")["position"] = {-0.68, 0.45, 0.01};
  test::object_named(environment, "egg cup")["position"] = {-0.68, 0.6, 0.01};
  const std::filesystem::path kitchen = scratch("packed_left_storage.json"), plan = scratch("packed_onion.plan.txt");
  write_file(kitchen, environment.dump(1));
  write_file(plan, "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | cutting board\n");

  Run placed = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()) + " --find-placement");
  INFO(placed.output);
  CHECK(placed.exit_code == 0);
  CHECK_THAT(placed.output, Catch::Contains("placement search: every step has a motion") &&
                                Catch::Contains("moved onion from [-0.450, 0.740, 0.010] to ") &&
                                Catch::Contains("moved meat tray from [-0.450, 0.370, 0.010] to "));
  CHECK_THAT(placed.output, Catch::Contains("step  2  Place onion"));
}

TEST_CASE("motion command: bad input names the file and the field, exit 2, nothing written") {
  const std::filesystem::path out = scratch("bad.traj.json");
  std::filesystem::remove(out);
  const std::filesystem::path plan = scratch("pick_onion_only.plan.txt");
  write_file(plan, "Pick | onion | Left hand | Left storage\n");

  SECTION("a plan step whose object has no pose") {
    json environment = read_json(kEnvironment);
    test::object_named(environment, "onion").erase("geometry");
    test::object_named(environment, "onion").erase("position");
    const std::filesystem::path kitchen = scratch("onion_without_pose.json");
    write_file(kitchen, environment.dump(1));
    Run run = run_motion("--env " + quoted(kitchen.string()) + " --plan " + quoted(plan.string()) + " --out " +
                         quoted(out.string()));
    INFO(run.output);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.output, Catch::Contains("onion_without_pose.json") && Catch::Contains("object \"onion\" has no pose"));
  }
  SECTION("a robot file with a missing joint") {
    json robot = read_json(kRobot);
    json& joints = robot["arm_model"]["joints"];
    joints.erase(joints.begin() + 2);  // no elbow
    const std::filesystem::path file = scratch("robot_without_elbow.json");
    write_file(file, robot.dump(1));
    Run run = run_motion("--env " + quoted(kEnvironment) + " --plan " + quoted(plan.string()) + " --robot " +
                         quoted(file.string()) + " --out " + quoted(out.string()));
    INFO(run.output);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.output, Catch::Contains("robot_without_elbow.json") && Catch::Contains("/arm_model/joints/2") &&
                               Catch::Contains("elbow_joint"));
  }
  SECTION("NaN in a pose") {
    json robot = read_json(kRobot);
    robot["arms"][1]["base"]["position"][1] = "NaN-marker";
    const std::filesystem::path file = scratch("robot_nan_base.json");
    std::string text = robot.dump(1);
    text.replace(text.find("\"NaN-marker\""), 12, "NaN");
    write_file(file, text);
    Run run = run_motion("--env " + quoted(kEnvironment) + " --plan " + quoted(plan.string()) + " --robot " +
                         quoted(file.string()) + " --out " + quoted(out.string()));
    INFO(run.output);
    CHECK(run.exit_code == 2);
    // JSON has no NaN: the file is rejected at the line that holds it.
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("NaN")), '\n');
    CHECK_THAT(run.output, Catch::Contains("robot_nan_base.json:" + std::to_string(line) + ": not valid JSON"));
  }
  SECTION("an infinite number in a pose") {
    json robot = read_json(kRobot);
    robot["arms"][0]["base"]["rpy"][2] = 1e308;
    std::string text = robot.dump(1);
    const std::string finite = json(1e308).dump();
    text.replace(text.find(finite), finite.size(), "1e400");
    const std::filesystem::path file = scratch("robot_infinite_yaw.json");
    write_file(file, text);
    Run run = run_motion("--env " + quoted(kEnvironment) + " --plan " + quoted(plan.string()) + " --robot " +
                         quoted(file.string()) + " --out " + quoted(out.string()));
    INFO(run.output);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.output, Catch::Contains("robot_infinite_yaw.json: /arms/0/base/rpy/2: JSON value refused: not a finite number"));
  }
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("motion command: a stored plan read from the knowledge base moves as its plan file does") {
  const std::filesystem::path folder = test::scratch_folder("motion/stored_plan");
  const std::string database = quoted((folder / "kb.db").string());
  const std::string foonkb = quoted(test::foonkb_binary().string()) + " --db " + database;
  Run planned = test::run_shell(foonkb + " plan --env " + quoted(kEnvironment) + " --targets " +
                                quoted(test::targets_file("onion_salad").string()) + " --out " +
                                quoted((folder / "plan.json").string()));
  INFO(planned.output);
  REQUIRE(planned.exit_code == 0);

  const std::string common = " --env " + quoted(kEnvironment) + " --seed 1";
  Run from_file = test::run_shell(foonkb + " motion --plan " + quoted((folder / "plan.json").string()) + common +
                                  " --out " + quoted((folder / "file.traj.json").string()));
  Run from_database = test::run_shell(foonkb + " motion --recipe onion_salad" + common + " --out " +
                                      quoted((folder / "stored.traj.json").string()));
  INFO(from_file.output << "\n" << from_database.output);
  CHECK(from_file.exit_code == 0);
  CHECK(from_database.exit_code == 0);
  CHECK_THAT(from_database.output, Catch::Contains("stored plan of onion_salad: 17 steps, planned in kitchen dual_ur3e"));
  const int steps_with_motion = count_lines_with(from_file.output, " rad");
  CHECK(steps_with_motion == 17);
  CHECK(count_lines_with(from_database.output, " rad") == steps_with_motion);
  CHECK(read_file(folder / "stored.traj.json") == read_file(folder / "file.traj.json"));

  // Exactly one of --plan and --recipe; an unknown recipe is not found, exit 3, and names it.
  Run unknown = test::run_shell(foonkb + " motion --recipe onion_soup" + common);
  CHECK(unknown.exit_code == 3);
  CHECK_THAT(unknown.output, Catch::Contains("no recipe 'onion_soup'"));
  CHECK(test::run_shell(foonkb + " motion" + common).exit_code == 1);
  CHECK(test::run_shell(foonkb + " motion --recipe onion_salad --plan " + quoted((folder / "plan.json").string()) + common)
            .exit_code == 1);
}
