// Pouring from a container held by its rim or edge (a board, a tray, a pan): it turns about the
// TCP, the far side going down, until the far edge is over the receiver's centre and its contents
// slide off there. The case: the shipped kitchen with a cut onion on the cutting board; the right hand
// picks the board up (by its edge nearest the arm: the board is wider than the gripper opens) and
// pours it into the bowl.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "planner/motion/arm.h"
#include "planner/motion/motion_planner.h"
#include "planner/task/plan.h"
#include "src/model/input_file.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/scratch.h"
#include "tests/support/solved_motions.h"

using namespace foonkb;
using namespace foonkb::motion;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

task::Environment kitchen_with_onion_on_board(const task::MotionLibrary& library) {
  json environment = read_json_file(test::environment_file());
  environment["objects"].push_back({{"name", "cut onion"},
                                    {"type", "ingredient"},
                                    {"place", "cutting board"},
                                    {"status", "cut"},
                                    {"geometry", {{"shape", "box"}, {"size", {0.06, 0.06, 0.02}}}}});
  test::object_named(environment, "cutting board")["contents"] = {"cut onion"};
  // The bowl 0.27 m from the right arm's base, between the spatula and the frying pan.
  test::object_named(environment, "bowl")["position"] = {0.45, 0.35, 0.01};
  const std::string file = test::write_scratch_file("motion/onion_on_board.json", environment.dump(1)).string();
  return task::Environment::load(file, library);
}

}  // namespace

TEST_CASE("a board held by its edge pours over its far edge: turned 60 degrees, that edge over the bowl") {
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const RobotModel robot = load_robot_model(default_robot_model_path());
  const task::Environment environment = kitchen_with_onion_on_board(library);
  const PlanMotions motions = test::solved_motions(robot, library, environment,
      "Pick | cutting board | Right hand | Workspace\nPour | cutting board | Right hand | bowl\n", "board_pour");

  // The board as the right hand holds it: the TCP on one edge, 1 cm in from it.
  const KitchenObject& board = motions.kitchen.solid("cutting board");
  const Eigen::Vector3d grasp = board.tool_to_object.inverse(Eigen::Isometry).translation();
  const bool short_edge = std::abs(grasp.x()) > std::abs(grasp.y());
  // The middle of the opposite edge, on the board's bottom face (board frame: 0.3 x 0.12 x 0.02 m).
  const Eigen::Vector3d far_edge = short_edge ? Eigen::Vector3d(grasp.x() > 0 ? -0.15 : 0.15, 0, -0.01)
                                              : Eigen::Vector3d(0, grasp.y() > 0 ? -0.06 : 0.06, -0.01);

  const StepMotion& pour = motions.steps[1];
  REQUIRE(pour.phases.size() == 4);
  CHECK(pour.phases[1].name == "tilt");
  const Arm arm(robot.arms[robot.arm_for_hand("Right hand")]);
  const Eigen::Isometry3d upright = arm.tool_pose(pour.phases[1].path.front());
  const Eigen::Isometry3d tilted = arm.tool_pose(pour.phases[1].path.back());
  const Eigen::Isometry3d board_upright = upright * board.tool_to_object;
  const Eigen::Isometry3d board_tilted = tilted * board.tool_to_object;

  // Upright, then turned 60 degrees from the vertical about the TCP, which stays where it is.
  CHECK(board_upright.linear().col(2).z() == Approx(1).margin(1e-3));
  CHECK(std::acos(board_tilted.linear().col(2).z()) == Approx(kPi / 3).margin(0.01));
  CHECK((tilted.translation() - upright.translation()).norm() < 0.002);
  // Tilted, the far edge is over the bowl's centre (0.45, 0.35), 10 or 5 cm above its rim (0.07 m
  // high: 1 cm region, 6 cm bowl); it went down to there, by the lever (0.29 m from a short
  // edge's grasp, 0.11 m from a long one's) times sin 60 degrees, the far side going down.
  const Eigen::Vector3d edge = board_tilted * far_edge;
  CHECK(edge.x() == Approx(0.45).margin(0.002));
  CHECK(edge.y() == Approx(0.35).margin(0.002));
  CHECK((std::abs(edge.z() - 0.17) < 0.002 || std::abs(edge.z() - 0.12) < 0.002));
  const double lever = short_edge ? 0.15 + std::abs(grasp.x()) : 0.06 + std::abs(grasp.y());
  const double above = far_edge.z() - grasp.z();  // the far edge's bottom above the TCP (-1 cm), upright
  CHECK((board_upright * far_edge).z() - edge.z() ==
        Approx(lever * std::sin(kPi / 3) + above * (1 - std::cos(kPi / 3))).margin(0.002));

  // The onion went with the pour; the board is still in the hand.
  CHECK(motions.kitchen.solid("cut onion").place == "bowl");
  CHECK(board.place == "Right hand");
}
