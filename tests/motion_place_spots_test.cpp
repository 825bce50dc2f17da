// Putting things down on a region: a held thing gets a free spot there that its arm reaches. The
// handover case: the right hand starts out holding the frying pan, the offline plan puts it down on
// the Workspace first, and every step of the plan gets a motion; with no room on the Workspace the
// step fails naming that. A region crowded so that its first grid spots are taken gives a spot that
// is free and reachable, the same one every time. The placement search makes room on a region where
// a held thing finds none by moving the things that stand there. On a region both hands work, a thing
// put down goes first where both arms can grasp it, midway between them; a tray that fits a region
// only turned across gets spots in those turns alone.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "planner/motion/arm.h"
#include "planner/motion/motion_planner.h"
#include "planner/motion/placement_search.h"
#include "planner/motion/place_spots.h"
#include "planner/motion/region_grid.h"
#include "src/model/input_file.h"
#include "planner/task/offline_planner.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::motion;
using nlohmann::json;

namespace {

// The shipped kitchen with the frying pan in the right hand from the start; `stove` the stove's
// position on the Workspace.
std::string kitchen_with_pan_in_hand(const std::string& name, const std::vector<double>& stove) {
  json environment = read_json_file(test::environment_file());
  json& pan = test::object_named(environment, "frying pan");
  pan["place"] = "Right hand";
  pan.erase("position");
  for (json& hand : environment["hands"])
    if (hand["name"] == "Right hand") hand["holding"] = "frying pan";
  test::object_named(environment, "stove")["position"] = {stove[0], stove[1], 0.01};
  return test::write_scratch_file("motion/" + name, environment.dump(1)).string();
}

// With the paper's six motions, whose onion salad plan puts the held pan down on the Workspace.
struct Handover {
  task::MotionLibrary library = test::library_with(test::kPaperMotions);
  RobotModel robot = load_robot_model(default_robot_model_path());
  task::Environment environment;
  task::Plan plan;
  Handover(const std::string& file, const std::string& recipe) : environment(task::Environment::load(file, library)) {
    const task::World world(library, environment);
    const task::PlanResult planned =
        task::OfflinePlanner(world, task::Targets::load(test::targets_file(recipe), library)).plan();
    INFO(planned.reason);
    REQUIRE(planned.solved());
    plan = planned.plan;
  }
  // Index of the first step that handles the frying pan.
  std::size_t first_pan_step() const {
    for (std::size_t i = 0; i < plan.steps.size(); ++i)
      for (const auto& [field, value] : plan.steps[i].arguments)
        if (value == "frying pan") return i;
    FAIL("no step handles the frying pan");
    return 0;
  }
};

// A hand-written kitchen: the robot file's two arms (bases at x = -0.3 and 0.3, y = 0.12), a
// Workspace both hands work and a Right storage only the right hand works, nothing on them; the
// right hand holds `held`, of `geometry`.
KitchenLayout kitchen_holding(const std::string& name, const std::string& held, const json& geometry, const RobotModel& robot) {
  const json environment = {
      {"name", name},
      {"regions",
       {{{"name", "Workspace"}, {"center", {0.0, 0.35, 0.005}}, {"size", {0.58, 0.6, 0.01}}},
        {{"name", "Right storage"}, {"center", {0.3, 0.42, 0.005}}, {"size", {0.2, 0.3, 0.01}}}}},
      {"hands",
       {{{"name", "Left hand"}, {"arm", "left"}, {"holding", "empty"}, {"reaches", {"Workspace"}}},
        {{"name", "Right hand"}, {"arm", "right"}, {"holding", held}, {"reaches", {"Workspace", "Right storage"}}}}},
      {"objects", {{{"name", held}, {"type", "container"}, {"place", "Right hand"}, {"geometry", geometry}}}}};
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const std::string file = test::write_scratch_file("motion/" + name + ".json", environment.dump(1)).string();
  return KitchenLayout::from_environment(task::Environment::load(file, library), robot);
}

}  // namespace

TEST_CASE("a thing put down on a region both hands work goes first where both arms grasp it, midway between them") {
  const RobotModel robot = load_robot_model(default_robot_model_path());
  const KitchenLayout kitchen =
      kitchen_holding("shared_workspace", "bowl", {{"shape", "cylinder"}, {"radius", 0.045}, {"height", 0.06}}, robot);
  const int left = robot.arm_for_hand("Left hand"), right = robot.arm_for_hand("Right hand");
  const KitchenRegion& workspace = *kitchen.find_region("Workspace");
  CHECK(workspace.arms == std::vector<int>{left, right});
  const KitchenObject& bowl = *kitchen.find("bowl");

  const std::vector<ReleaseSpot> spots = place_spots(kitchen, kitchen, workspace, bowl, robot, right);
  REQUIRE(spots.size() == PlaceSpotSettings{}.max_spots);
  // By hand: the grid's columns nearest x = 0 are -0.005 and 0.025 (from -0.29 + 0.045 in 3 cm
  // steps); midway between the bases is the first, every spot of the empty Workspace near it is
  // reached by both arms, and a bowl turns freely.
  CHECK(std::abs(spots.front().bottom.x() - -0.005) < 1e-9);
  for (const ReleaseSpot& spot : spots) {
    INFO("spot " << spot.bottom.transpose());
    CHECK(std::abs(spot.bottom.x()) < 0.1);
    CHECK(reaches(robot, left, bowl, spot.bottom));
    CHECK(reaches(robot, right, bowl, spot.bottom));
    CHECK(spot.turns.size() == 4);
  }

  // On the Right storage only the right hand works: the spot nearest its base comes first, whether or
  // not the left arm could grasp there.
  const KitchenRegion& storage = *kitchen.find_region("Right storage");
  CHECK(storage.arms == std::vector<int>{right});
  const std::vector<ReleaseSpot> own = place_spots(kitchen, kitchen, storage, bowl, robot, right);
  REQUIRE(!own.empty());
  const Eigen::Vector2d base = robot.arms[right].base.translation().head<2>();
  for (std::size_t i = 1; i < own.size(); ++i)
    CHECK((own[i - 1].bottom.head<2>() - base).norm() <= (own[i].bottom.head<2>() - base).norm() + 1e-12);
}

TEST_CASE("a tray that fits a region only turned across gets spots in those turns alone, and is released in them") {
  const RobotModel robot = load_robot_model(default_robot_model_path());
  // 0.22 m by 0.16 m on a Right storage 0.2 m wide: by hand, only with its short side along x.
  KitchenLayout kitchen = kitchen_holding("turned_tray", "baking tray", {{"shape", "box"}, {"size", {0.22, 0.16, 0.02}}}, robot);
  const int right = robot.arm_for_hand("Right hand");
  // Held square to the table's axes (as one picked up from it is), its long side along x.
  KitchenObject& tray = *kitchen.find("baking tray");
  const Eigen::Isometry3d tcp = tray.pose * tray.tool_to_object.inverse(Eigen::Isometry);
  tray.pose.linear() = Eigen::Matrix3d::Identity();
  tray.tool_to_object = tcp.inverse(Eigen::Isometry) * tray.pose;
  const KitchenRegion& storage = *kitchen.find_region("Right storage");
  const std::vector<ReleaseSpot> spots = place_spots(kitchen, kitchen, storage, tray, robot, right);
  REQUIRE(!spots.empty());
  const auto across_x = [&](double turn) {
    KitchenObject turned = tray;
    turned.pose.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * tray.pose.linear();
    return half_footprint(turned.shape, turned.pose).x();
  };
  for (const ReleaseSpot& spot : spots) {
    INFO("spot " << spot.bottom.transpose());
    REQUIRE(spot.turns.size() == 2);  // half a turn apart: the same footprint
    for (double turn : spot.turns) CHECK(std::abs(across_x(turn) - 0.08) < 1e-9);
    CHECK(std::abs(spot.bottom.x() - 0.3) <= 0.02 + 1e-9);  // wholly on the region
    // One place target per turn, each releasing the tray with its short side along x.
    const std::vector<LineTarget> targets = place_targets(tray, {spot}, MotionPoseSettings{});
    REQUIRE(targets.size() == 2);
    for (const LineTarget& target : targets) {
      KitchenObject released = tray;
      released.pose = target.end * tray.tool_to_object;
      CHECK(std::abs(half_footprint(released.shape, released.pose).x() - 0.08) < 1e-9);
    }
  }
}

TEST_CASE("the right hand holding the frying pan puts it down on a free spot of the Workspace, and every step gets a motion") {
  // The stove at the Workspace's left, so that the pan has room beside the cutting board.
  Handover handover(kitchen_with_pan_in_hand("pan_in_hand_kitchen.json", {-0.16, 0.47}), "onion_salad");
  const task::PlanStep& put_down = handover.plan.steps[handover.first_pan_step()];
  CHECK(put_down.motion == "Place");
  CHECK(*put_down.argument("hand") == "Right hand");
  CHECK(*put_down.argument("location") == "Workspace");

  const MotionPlanner planner(handover.robot, handover.library, handover.environment, StepPlannerSettings{});
  const PlanMotions motions = planner.plan(handover.plan);
  REQUIRE(motions.steps.size() == handover.plan.steps.size());
  for (const StepMotion& step : motions.steps) {
    INFO("step " << step.step + 1 << " " << step.name << ": " << step.failure);
    CHECK(step.solved);
  }
  CHECK(motions.solved());
}

TEST_CASE("with no room for the held frying pan on the Workspace, the put-down fails naming the missing spot") {
  Handover handover(kitchen_with_pan_in_hand("pan_in_hand_full_workspace.json", {0.0, 0.43}), "onion_salad");
  const MotionPlanner planner(handover.robot, handover.library, handover.environment, StepPlannerSettings{});
  const PlanMotions motions = planner.plan(handover.plan);
  REQUIRE(!motions.solved());
  const StepMotion& failed = motions.steps.back();
  CHECK(static_cast<std::size_t>(failed.step) == handover.first_pan_step());
  CHECK(failed.failure == "no free spot within reach for frying pan on Workspace (Right hand)");
}

TEST_CASE("the placement search makes room in the Right storage for the frying pan the right hand puts down there") {
  // tomato_salad's plan puts the held pan down in the Right storage, where the utensils leave no room.
  Handover handover(kitchen_with_pan_in_hand("pan_in_hand_storage.json", {0.0, 0.43}), "tomato_salad");
  const task::PlanStep& put_down = handover.plan.steps[handover.first_pan_step()];
  REQUIRE(put_down.motion == "Place");
  REQUIRE(*put_down.argument("location") == "Right storage");
  const MotionPlanner planner(handover.robot, handover.library, handover.environment, StepPlannerSettings{});
  const PlanMotions as_given = planner.plan(handover.plan);
  REQUIRE(!as_given.solved());
  CHECK(as_given.steps.back().failure == "no free spot within reach for frying pan on Right storage (Right hand)");

  const PlacementResult placed = PlacementSearch(planner, PlacementSettings{}).find(handover.plan);
  INFO(placed.report);
  REQUIRE(placed.found);
  REQUIRE(!placed.moves.empty());
  for (const PlacementMove& move : placed.moves) CHECK(placed.kitchen.find(move.object)->place == "Right storage");
  CHECK(planner.plan(handover.plan, placed.kitchen).solved());
}

TEST_CASE("a region whose first grid spots are taken gives the held thing a free spot its arm reaches") {
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const RobotModel robot = load_robot_model(default_robot_model_path());
  const task::Environment environment =
      task::Environment::load(kitchen_with_pan_in_hand("pan_in_hand_crowded.json", {-0.16, 0.47}), library);
  KitchenLayout kitchen = KitchenLayout::from_environment(environment, robot);
  const int right = robot.arm_for_hand("Right hand");
  const KitchenObject pan = *kitchen.find("frying pan");  // a copy: crates are added to the kitchen
  const KitchenRegion workspace = *kitchen.find_region("Workspace");

  // Crates on the spots the empty-handed search gives first, so that its best spots are taken.
  const PlaceSpotSettings settings;
  const std::vector<ReleaseSpot> first = place_spots(kitchen, kitchen, workspace, pan, robot, right, settings);
  REQUIRE(first.size() >= 3);
  int crates = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    KitchenObject crate;
    crate.name = "crate " + std::to_string(i);
    crate.kind = task::EntityKind::Container;
    crate.shape = Shape::box(Eigen::Vector3d(0.1, 0.1, 0.05));
    crate.has_geometry = true;
    crate.place = "Workspace";
    crate.pose.translation() = first[i].bottom + Eigen::Vector3d(0, 0, 0.025);
    if (!kitchen.footprint_free(crate, first[i].bottom.head<2>())) continue;
    kitchen.objects.push_back(crate);
    ++crates;
  }
  REQUIRE(crates >= 1);
  CHECK(!kitchen.footprint_free(pan, first.front().bottom.head<2>()));  // the best spot is taken

  const std::vector<ReleaseSpot> spots = place_spots(kitchen, kitchen, workspace, pan, robot, right, settings);
  REQUIRE(!spots.empty());
  const std::vector<ReleaseSpot> again = place_spots(kitchen, kitchen, workspace, pan, robot, right, settings);
  REQUIRE(again.size() == spots.size());  // deterministic
  for (std::size_t i = 0; i < spots.size(); ++i) {
    CHECK(again[i].bottom == spots[i].bottom);
    CHECK(again[i].turns == spots[i].turns);
  }
  CHECK(spots.front().bottom != first.front().bottom);
  const Arm arm(robot.arms[right]);
  for (const ReleaseSpot& spot : spots) {
    INFO("spot " << spot.bottom.transpose());
    CHECK(kitchen.footprint_free(pan, spot.bottom.head<2>()));
    CHECK(std::abs(spot.bottom.z() - (workspace.center.z() + workspace.size.z() / 2)) < 1e-12);
    // Some top-down place pose there, and the approach above it, has an inverse-kinematics solution.
    const std::vector<LineTarget> targets = place_targets(pan, {spot}, MotionPoseSettings{});
    CHECK(std::any_of(targets.begin(), targets.end(), [&](const LineTarget& target) {
      return !arm.inverse(target.start, robot.arms[right].home).empty() && !arm.inverse(target.end, robot.arms[right].home).empty();
    }));
  }
}
