// The poses a step tries, given where things stand, each case a small hand-written kitchen with its
// expected result worked out first: a thing put into a container far from the arm is let go of over
// a spot nearer the arm within the container's walls, food also tilted; a machine with a pan on it
// is switched on at its front face; a wide bowl next to the arm's own base is grasped round its rim
// from the side nearest the arm.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "planner/motion/arm.h"
#include "planner/motion/motion_planner.h"
#include "planner/task/plan.h"
#include "src/model/input_file.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/shipped_motion_data.h"
#include "tests/support/scratch.h"
#include "tests/support/solved_motions.h"

using namespace foonkb;
using namespace foonkb::motion;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Kitchen : test::ShippedMotionData {
  task::Environment environment(const std::string& name) const {
    return task::Environment::load(test::write_scratch_file("motion/" + name, document.dump(1)).string(), library);
  }
  Eigen::Isometry3d tool_pose(const std::string& hand, const JointVector& joints) const {
    return Arm(robot.arms[robot.arm_for_hand(hand)]).tool_pose(joints);
  }
  Eigen::Vector2d base(const std::string& hand) const {
    return robot.arms[robot.arm_for_hand(hand)].base.translation().head<2>();
  }
};

KitchenObject round_thing(const std::string& name, task::EntityKind kind, double radius, double height,
                          const Eigen::Vector3d& bottom) {
  KitchenObject object;
  object.name = name;
  object.kind = kind;
  object.shape = Shape::cylinder(radius, height);
  object.has_geometry = true;
  object.pose.translation() = bottom + Eigen::Vector3d(0, 0, height / 2);
  return object;
}

// Held as a top grasp holds it: upright, the TCP on its axis 20 mm below its top.
KitchenObject held_by_top_grasp(KitchenObject object) {
  object.tool_to_object = Eigen::Isometry3d::Identity();
  object.tool_to_object.linear() = top_down(0).transpose();
  object.tool_to_object.translation() = Eigen::Vector3d(0, 0, object.shape.height() / 2 - 0.02);
  return object;
}

Eigen::Vector3d released_bottom(const KitchenObject& held, const LineTarget& target) {
  KitchenObject placed = held;
  placed.pose = target.end * held.tool_to_object;
  return placed.bottom();
}

}  // namespace

TEST_CASE("releases into a container: the centre, then spots within its walls nearest the arm, food also tilted") {
  const Eigen::Vector3d arm_base(-0.3, 0.12, 0);
  // A bowl of radius 0.09 m (inside its 5 mm wall: 0.085) at (0.2, 0.12), its floor at 0.02 m.
  const KitchenObject bowl = round_thing("bowl", task::EntityKind::Container, 0.09, 0.06, {0.2, 0.12, 0.01});
  const MotionPoseSettings settings;

  SECTION("an onion (radius 0.04): off the centre by 2 and 4 cm (6 would cross the wall), in 5 directions") {
    const KitchenObject onion = held_by_top_grasp(round_thing("onion", task::EntityKind::Ingredient, 0.04, 0.07, {0, 0, 0.3}));
    const std::vector<LineTarget> targets = support_release_targets(onion, bowl, 0.02, arm_base, settings);
    // 1 + 10 spots, 4 yaws each, upright and tilted by 15 and 30 degrees.
    REQUIRE(targets.size() == 3 * 4 * 11);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d bottom = released_bottom(onion, targets[static_cast<std::size_t>(k)]);
      CHECK(bottom.x() == Approx(0.2));
      CHECK(bottom.y() == Approx(0.12));
      CHECK(bottom.z() == Approx(0.025));  // 5 mm above the floor
    }
    // Then the spot 4 cm from the centre straight towards the arm (-x), the nearest to it.
    const Eigen::Vector3d nearest = released_bottom(onion, targets[4]);
    CHECK(nearest.x() == Approx(0.16));
    CHECK(nearest.y() == Approx(0.12));
    for (std::size_t t = 4; t < 44; ++t) {
      const Eigen::Vector3d bottom = released_bottom(onion, targets[t]);
      CHECK((bottom.head<2>() - Eigen::Vector2d(0.2, 0.12)).norm() <= 0.045 + 1e-9);
      CHECK((bottom.head<2>() - arm_base.head<2>()).norm() >= 0.46 - 1e-9);
      CHECK(targets[t].end.linear().col(2).z() == Approx(-1));  // upright: the TCP points down
    }
    // The last: tilted 30 degrees, the wrist towards the arm (the TCP's z leans away from it, +x),
    // the onion's lowest point 5 mm above the floor: its centre 0.035 cos 30 + 0.04 sin 30 above that.
    const LineTarget& tilted = targets.back();
    CHECK(std::acos(-tilted.end.linear().col(2).z()) == Approx(kPi / 6).margin(1e-6));
    CHECK(tilted.end.linear()(0, 2) > 0.45);
    CHECK((tilted.end * onion.tool_to_object).translation().z() == Approx(0.025 + 0.035 * std::cos(kPi / 6) + 0.04 * 0.5));
  }

  SECTION("a box larger than the bowl (a napkin, 0.22 x 0.16 m): only the centre, in eight yaws, not tilted") {
    KitchenObject napkin;
    napkin.name = "napkin";
    napkin.kind = task::EntityKind::Container;
    napkin.shape = Shape::box({0.22, 0.16, 0.005});
    napkin.has_geometry = true;
    napkin = held_by_top_grasp(napkin);
    const std::vector<LineTarget> targets = support_release_targets(napkin, bowl, 0.02, arm_base, settings);
    REQUIRE(targets.size() == 8);
    for (const LineTarget& target : targets) CHECK(released_bottom(napkin, target).head<2>().isApprox(Eigen::Vector2d(0.2, 0.12)));
  }
}

TEST_CASE("an onion put into a bowl beyond the reach of an upright release over its centre is let go of nearer the arm") {
  Kitchen kitchen;
  // A wide bowl on the Workspace 0.52 m from the left arm's base, at (0.2, 0.26) (clear of the stove
  // and the cutting board). Over its centre, a top-down release 8 cm above the floor is out of the
  // UR3e's reach (about 0.45 m at that height).
  json& bowl = test::object_named(kitchen.document, "bowl");
  bowl["place"] = "Workspace";
  bowl["position"] = {0.2, 0.26, 0.01};
  bowl["geometry"] = {{"shape", "cylinder"}, {"radius", 0.09}, {"height", 0.06}};
  const task::Environment environment = kitchen.environment("far_bowl.json");
  const PlanMotions motions = test::solved_motions(kitchen.robot, kitchen.library, environment,
      "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | bowl\n", "far_bowl");

  const StepMotion& place = motions.steps[1];
  REQUIRE(place.phases.size() == 4);
  const KitchenObject& onion = motions.kitchen.solid("onion");
  CHECK(onion.place == "bowl");
  KitchenObject released = onion;
  released.pose = kitchen.tool_pose("Left hand", place.phases[1].path.back()) * onion.tool_to_object;
  // Within the bowl's walls (0.085 m inside, less the onion's 0.04 m), nearer the arm than its centre.
  const Eigen::Vector2d centre(0.2, 0.26);
  CHECK((released.pose.translation().head<2>() - centre).norm() <= 0.045 + 1e-6);
  CHECK((released.pose.translation().head<2>() - kitchen.base("Left hand")).norm() < (centre - kitchen.base("Left hand")).norm());
  // Over the floor (0.025 m with the 5 mm gap), below the rim (0.07 m).
  CHECK(released.pose.translation().z() < 0.07);
}

TEST_CASE("a stove with a frying pan on it is switched on at its front face, not over the pan") {
  Kitchen kitchen;
  // The stove (0.24 m square, 0.08 m high on the 1 cm Workspace) at (0, 0.43): its front face, towards
  // the robot, at y = 0.31, its top at z = 0.09, the switch 2 cm below. The pan (radius 0.11, 5 cm high)
  // on it fills its top: a press over the centre would go through the pan.
  json& pan = test::object_named(kitchen.document, "frying pan");
  pan["place"] = "stove";
  pan.erase("position");
  test::object_named(kitchen.document, "stove")["contents"] = {"frying pan"};
  const task::Environment environment = kitchen.environment("pan_on_stove.json");
  const PlanMotions motions =
      test::solved_motions(kitchen.robot, kitchen.library, environment, "Turn on | stove | Left hand\n", "pan_on_stove");

  const StepMotion& press = motions.steps[0];
  REQUIRE(press.phases.size() == 4);
  CHECK(press.phases[1].name == "press");
  const Eigen::Isometry3d in = kitchen.tool_pose("Left hand", press.phases[1].path.back());
  // The TCP 5 mm into the front face (straight in: y 0.315; at 45 degrees: y 0.3135, z 0.0665),
  // pointing into it (+y), below the top.
  CHECK(in.translation().y() == Approx(0.314).margin(0.002));
  CHECK(in.translation().z() < 0.075);
  CHECK(in.translation().z() > 0.06);
  CHECK(in.linear().col(2).y() > 0.7);
}

TEST_CASE("a wide bowl beside the arm's own base is grasped round its rim from the side nearest the arm") {
  Kitchen kitchen;
  // A bowl of radius 0.07 m on the Workspace at (-0.1, 0.12), 0.2 m from the left arm's base at
  // (-0.3, 0.12): a rim grasp on the near side (0.13 m from the base) folds the gripper into the
  // shoulder. The cutting board is taken out of its way.
  json& bowl = test::object_named(kitchen.document, "bowl");
  bowl["place"] = "Workspace";
  bowl["position"] = {-0.1, 0.12, 0.01};
  bowl["geometry"] = {{"shape", "cylinder"}, {"radius", 0.07}, {"height", 0.07}};
  json& objects = kitchen.document["objects"];
  for (auto object = objects.begin(); object != objects.end(); ++object)
    if ((*object)["name"] == "cutting board") {
      objects.erase(object);
      break;
    }
  const task::Environment environment = kitchen.environment("bowl_by_the_base.json");
  const PlanMotions motions =
      test::solved_motions(kitchen.robot, kitchen.library, environment, "Pick | bowl | Left hand | Workspace\n", "bowl_by_the_base");

  const Eigen::Isometry3d grasp = kitchen.tool_pose("Left hand", motions.steps[0].phases[1].path.back());
  const Eigen::Vector2d centre(-0.1, 0.12);
  // On the rim (1 cm in from it: 0.06 m from the centre), not at its point nearest the base (0.14 m
  // from it): 45 degrees round or more, at least 0.16 m from the base.
  CHECK((grasp.translation().head<2>() - centre).norm() == Approx(0.06).margin(0.002));
  CHECK((grasp.translation().head<2>() - kitchen.base("Left hand")).norm() > 0.16);
}
