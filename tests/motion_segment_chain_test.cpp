// Robot segments done in turn around other agents' steps (a cook script's human steps): the solid
// kitchen one segment leaves is carried into the next one's logical kitchen. What stayed keeps its
// pose (turned as it was), what moved gets a free default slot, contents stay on their containers'
// floors; and a thing put back where it started returns to its spot in the first kitchen.
#include <catch2/catch.hpp>
#include <string>

#include "planner/motion/segment_chain.h"
#include "planner/task/plan.h"
#include "src/model/input_file.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/shipped_motion_data.h"

using namespace foonkb;
using namespace foonkb::motion;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Shipped : test::ShippedMotionData {
  // The shipped kitchen with `name` moved to `place` (no position: where exactly is the layout's).
  task::Environment with_moved(const std::string& name, const std::string& place) const {
    json changed = document;
    json& object = test::object_named(changed, name);
    object["place"] = place;
    object.erase("position");
    return task::Environment::parse(changed, "moved_" + name + ".json", library);
  }
};

void check_same_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  CHECK((a.translation() - b.translation()).norm() < 1e-9);
  CHECK((a.linear() - b.linear()).norm() < 1e-9);
}

}  // namespace

TEST_CASE("a carried kitchen keeps what stayed where it was and lays out what another agent moved") {
  Shipped shipped;
  const task::Environment first = task::Environment::parse(shipped.document, "first.json", shipped.library);
  KitchenLayout left = KitchenLayout::from_environment(first, shipped.robot);
  // The robot put the knife down on the Workspace, turned a quarter.
  KitchenObject* knife = left.find("knife");
  REQUIRE(knife);
  Eigen::Isometry3d put_down = Eigen::Isometry3d::Identity();
  put_down.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  put_down.translation() = Eigen::Vector3d(0.2, 0.25, 0.01 + knife->shape.height() / 2);
  left.move("knife", put_down);
  knife->place = "Workspace";

  // Then a person moved the rice bowl (with its rice) onto the Workspace as well.
  json next_document = shipped.document;
  json& knife_entry = test::object_named(next_document, "knife");
  knife_entry["place"] = "Workspace";
  knife_entry.erase("position");
  json& rice_bowl = test::object_named(next_document, "rice bowl");
  rice_bowl["place"] = "Workspace";
  rice_bowl.erase("position");
  const task::Environment next = task::Environment::parse(next_document, "next.json", shipped.library);

  const KitchenLayout carried = left.carried_into(next, shipped.robot);
  check_same_pose(carried.solid("knife").pose, put_down);
  check_same_pose(carried.solid("onion").pose, left.solid("onion").pose);
  check_same_pose(carried.solid("stove").pose, left.solid("stove").pose);
  const KitchenObject& bowl = carried.solid("rice bowl");
  CHECK(bowl.place == "Workspace");
  CHECK(carried.footprint_free(bowl, bowl.bottom().head<2>()));
  CHECK(carried.find_region("Workspace"));
  // On the Workspace's top, and no longer in the left storage.
  CHECK(std::abs(bowl.bottom().z() - 0.01) < 1e-9);
  CHECK(bowl.bottom().x() > -0.29);
  // The rice went along, on the bowl's floor.
  const KitchenObject& rice = carried.solid("rice");
  CHECK(rice.place == "rice bowl");
  CHECK((rice.pose.translation().head<2>() - bowl.pose.translation().head<2>()).norm() < 1e-9);
  CHECK(rice.bottom().z() > bowl.bottom().z());
  CHECK(rice.top() < bowl.top());
}

TEST_CASE("a chain of segments picks a thing up where the segment before put it and returns it to its first spot") {
  Shipped shipped;
  const task::Environment first = task::Environment::parse(shipped.document, "first.json", shipped.library);
  const task::Plan put_down = task::parse_plan_text("Pick | knife | Right hand | Right storage\n"
                                                    "Place | knife | Right hand | Workspace\n",
                                                    "segment_1.txt", shipped.library);
  // Between the segments a person works; the knife stays where the robot left it.
  const task::Environment second = shipped.with_moved("knife", "Workspace");
  const task::Plan put_back = task::parse_plan_text("Pick | knife | Right hand | Workspace\n"
                                                    "Place | knife | Right hand | Right storage\n",
                                                    "segment_2.txt", shipped.library);
  const std::vector<PlanMotions> chain =
      plan_segment_chain(shipped.robot, shipped.library, {{first, put_down}, {second, put_back}}, StepPlannerSettings{});
  REQUIRE(chain.size() == 2);
  for (const PlanMotions& segment : chain)
    for (const StepMotion& step : segment.steps) {
      INFO(step.name << ": " << step.failure);
      CHECK(step.solved);
    }
  REQUIRE(chain[0].solved());
  REQUIRE(chain[1].solved());
  // The first segment left the knife on the Workspace; the second found it there.
  const Eigen::Vector3d left_at = chain[0].kitchen.solid("knife").bottom();
  CHECK(chain[0].kitchen.solid("knife").place == "Workspace");
  check_same_pose(chain[0].kitchen.carried_into(second, shipped.robot).solid("knife").pose, chain[0].kitchen.solid("knife").pose);
  // The second put it back on its spot of the first kitchen, not on a default slot.
  const Eigen::Vector3d home = KitchenLayout::from_environment(first, shipped.robot).solid("knife").bottom();
  CHECK((chain[1].kitchen.solid("knife").bottom() - home).head<2>().norm() < 1e-6);
  CHECK((left_at - home).head<2>().norm() > 0.1);
}

TEST_CASE("a chain stops at the first segment without a motion for every step") {
  Shipped shipped;
  // The onion sits 0.82 m from the right arm's base: out of its reach.
  const task::Environment first = task::Environment::parse(shipped.document, "first.json", shipped.library);
  json far = shipped.document;
  for (json& hand : far["hands"]) hand.erase("reaches");
  const task::Environment unreachable = task::Environment::parse(far, "far.json", shipped.library);
  const task::Plan out_of_reach =
      task::parse_plan_text("Pick | onion | Right hand | Left storage\n", "segment_1.txt", shipped.library);
  const task::Plan never_reached =
      task::parse_plan_text("Pick | knife | Right hand | Right storage\n", "segment_2.txt", shipped.library);
  const std::vector<PlanMotions> chain = plan_segment_chain(
      shipped.robot, shipped.library, {{unreachable, out_of_reach}, {first, never_reached}}, StepPlannerSettings{});
  REQUIRE(chain.size() == 1);
  CHECK_FALSE(chain[0].solved());
  CHECK(chain[0].steps.back().failure.find("onion") != std::string::npos);
}
