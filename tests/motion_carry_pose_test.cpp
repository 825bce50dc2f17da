// Where an arm rests between its steps: at home with its hand empty, at its carry point while it
// holds something. The case: a 30 cm ladle in the Right storage, picked up and put back by the
// right hand. Held at home, the ladle's near end would lie against the arm's shoulder; at the carry
// point (0.35, 0.42, 0.25), out in front of the base and above the table, it is clear of the arm.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "planner/motion/arm.h"
#include "planner/motion/motion_planner.h"
#include "planner/task/plan.h"
#include "src/model/error.h"
#include "src/model/input_file.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/scratch.h"
#include "tests/support/solved_motions.h"

using namespace foonkb;
using namespace foonkb::motion;
using nlohmann::json;

namespace {

// The shipped kitchen with a ladle where the spatula stands; held by `holding` from the start (then
// without the plate and the bowl, so that the Right storage has room to put it down).
task::Environment kitchen_with_ladle(const task::MotionLibrary& library, const std::string& holding) {
  json environment = read_json_file(test::environment_file());
  if (!holding.empty()) {
    json& objects = environment["objects"];
    for (const std::string name : {"plate", "bowl"})
      objects.erase(std::find_if(objects.begin(), objects.end(), [&](const json& object) { return object["name"] == name; }));
  }
  json& ladle = test::object_named(environment, "spatula");
  ladle["name"] = "ladle";
  ladle["geometry"] = {{"shape", "box"}, {"size", {0.3, 0.07, 0.05}}};
  if (!holding.empty()) {
    ladle["place"] = holding;
    ladle.erase("position");
    for (json& hand : environment["hands"])
      if (hand["name"] == holding) hand["holding"] = "ladle";
  }
  const std::string file = test::write_scratch_file("motion/ladle_" + std::to_string(holding.size()) + ".json", environment.dump(1)).string();
  return task::Environment::load(file, library);
}

}  // namespace

TEST_CASE("an arm holding a ladle rests at its carry point, clear of its shoulder, and at home with its hand empty") {
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const RobotModel robot = load_robot_model(default_robot_model_path());
  const int right = robot.arm_for_hand("Right hand");
  REQUIRE(robot.arms[right].carry_point);
  const Eigen::Vector3d carry(0.35, 0.42, 0.25);
  CHECK((*robot.arms[right].carry_point - carry).norm() < 1e-12);

  const task::Environment environment = kitchen_with_ladle(library, "");
  const PlanMotions motions = test::solved_motions(robot, library, environment,
      "Pick | ladle | Right hand | Right storage\nPlace | ladle | Right hand | Right storage\n", "ladle_plan");

  // After the pick the arm rests with the TCP at the carry point, pointing down.
  const Arm arm(robot.arms[right]);
  const MotionPhase& rest = motions.steps[0].phases.back();
  CHECK(rest.name == "return");
  const Eigen::Isometry3d resting = arm.tool_pose(rest.path.back());
  CHECK((resting.translation() - carry).norm() < 1e-6);
  CHECK(resting.linear().col(2).z() == Approx(-1).margin(1e-6));
  // After the put-down, at home.
  CHECK((motions.steps[1].phases.back().path.back() - robot.arms[right].home).norm() < 1e-12);

  // The ladle as the pick left it, held at home: the shoulder touches it; at the carry rest: free.
  KitchenLayout after_pick = MotionPlanner(robot, library, environment, StepPlannerSettings{}).initial_kitchen();
  CollisionScene scene(robot);
  after_pick.fill_scene(scene, robot);
  scene.remove_fixed("ladle");
  const Eigen::Isometry3d grasp = arm.tool_pose(motions.steps[0].phases[1].path.back());
  scene.attach(right, "ladle", Shape::box({0.3, 0.07, 0.05}), grasp.inverse(Eigen::Isometry) * after_pick.solid("ladle").pose);
  const auto at_home = scene.collision(right, robot.arms[right].home);
  REQUIRE(at_home);
  CHECK(at_home->describe() == "right_shoulder_link and ladle");
  CHECK_FALSE(scene.collision(right, rest.path.back()));
}

TEST_CASE("an arm that starts out holding a ladle starts at its carry point, the other one at home") {
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const RobotModel robot = load_robot_model(default_robot_model_path());
  const int right = robot.arm_for_hand("Right hand"), left = robot.arm_for_hand("Left hand");
  const task::Environment environment = kitchen_with_ladle(library, "Right hand");
  const task::Plan plan = task::parse_plan_text("Place | ladle | Right hand | Right storage\n", "ladle_put_down", library);
  const MotionPlanner planner(robot, library, environment, StepPlannerSettings{});
  const PlanMotions motions = planner.plan(plan);
  REQUIRE(motions.steps.size() == 1);
  INFO(motions.steps[0].failure);
  REQUIRE(motions.solved());
  const Eigen::Isometry3d start = Arm(robot.arms[right]).tool_pose(motions.initial_joints[right]);
  CHECK((start.translation() - Eigen::Vector3d(0.35, 0.42, 0.25)).norm() < 1e-6);
  CHECK((motions.initial_joints[left] - robot.arms[left].home).norm() < 1e-12);
  CHECK((motions.steps[0].phases.back().path.back() - robot.arms[right].home).norm() < 1e-12);
}

TEST_CASE("a robot file whose carry point is not three numbers is refused at its file and JSON path") {
  json robot_file = read_json_file(default_robot_model_path().string(), "robot file");
  robot_file["arms"][1]["carry_point"] = json::array({0.35, 0.42});
  const std::string file = test::write_scratch_file("motion/short_carry_point_robot.json", robot_file.dump(1)).string();
  try {
    load_robot_model(file);
    FAIL("the robot file loaded: " << file);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == file);
    CHECK(error.where().field == "/arms/1/carry_point");
    CHECK_THAT(error.message(), Catch::Contains("3 numbers"));
  }
}
