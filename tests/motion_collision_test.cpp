// Collision model and the two planners on hand-built scenes: what touches, what is skipped, a detour
// RRT-Connect finds where the straight line is blocked, and the failures named in robot terms.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "planner/motion/straight_line_planner.h"
#include "planner/motion/transfer_planner.h"
#include "tests/support/project_files.h"

using namespace foonkb::motion;

namespace {


const RobotModel& robot() {
  static const RobotModel model = load_robot_model(foonkb::test::robot_file());
  return model;
}

constexpr int kLeft = 0;

Eigen::Isometry3d top_down_at(const Eigen::Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // TCP z down
  pose.translation() = position;
  return pose;
}

Eigen::Isometry3d at(const Eigen::Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  return pose;
}

// The left arm's joints for a top-down TCP at `position`, nearest its home.
JointVector left_reaching(const CollisionScene& scene, const Eigen::Vector3d& position) {
  std::vector<JointVector> solutions = scene.arm(kLeft).inverse(top_down_at(position), robot().arms[kLeft].home);
  REQUIRE_FALSE(solutions.empty());
  return solutions.front();
}

void add_table(CollisionScene& scene) { scene.add_fixed("table", Shape::box({1.5, 0.8, 0.04}), at({0, 0.4, -0.02})); }

// Every state along `path`, every `resolution` radians, is collision-free.
bool path_is_free(CollisionScene& scene, int arm, const std::vector<JointVector>& path, double resolution) {
  if (scene.collision(arm, path.front())) return false;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (segment_collision(scene, arm, path[i - 1], path[i], resolution)) return false;
  return true;
}

}  // namespace

TEST_CASE("collision: the home pose is free, a TCP below the table top and a gripper inside a box are not") {
  CollisionScene scene(robot());
  add_table(scene);
  CHECK_FALSE(scene.collision(kLeft, robot().arms[kLeft].home));
  CHECK(scene.all_contacts().empty());

  // 30 cm in front of the left base, 10 cm above the table: free.
  const Eigen::Vector3d front = robot().arms[kLeft].base.translation() + Eigen::Vector3d(0, 0.3, 0);
  CHECK_FALSE(scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.10))));
  // The same spot 3 cm into the table: the gripper and the table.
  auto into_table = scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, -0.03)));
  REQUIRE(into_table);
  CHECK(into_table->describe() == "left_gripper and table");

  // A crate around the free spot: now that spot collides too, naming the crate.
  scene.add_fixed("crate", Shape::box({0.2, 0.2, 0.2}), at(front + Eigen::Vector3d(0, 0, 0.10)));
  auto in_crate = scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.10)));
  REQUIRE(in_crate);
  CHECK(in_crate->second == "crate");
  CHECK(in_crate->first.rfind("left_", 0) == 0);
  scene.remove_fixed("crate");
  CHECK_FALSE(scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.10))));
}

TEST_CASE("collision: the two arms reaching the same spot collide with each other") {
  CollisionScene scene(robot());
  const Eigen::Vector3d middle(0, 0.3, 0.15);
  JointVector left = left_reaching(scene, middle);
  CHECK_FALSE(scene.collision(kLeft, left));  // the right arm is at home
  std::vector<JointVector> right = scene.arm(1).inverse(top_down_at(middle), robot().arms[1].home);
  REQUIRE_FALSE(right.empty());
  auto contact = scene.collision(1, right.front());
  REQUIRE(contact);
  CHECK(contact->first.rfind("right_", 0) == 0);
  CHECK(contact->second.rfind("left_", 0) == 0);
}

TEST_CASE("collision: a folded arm hits itself, the bodies of one arm's chain that always touch are not reported") {
  CollisionScene scene(robot());
  // Elbow folded right back: the wrist comes down onto the shoulder and upper arm.
  JointVector folded = robot().arms[kLeft].home;
  folded[2] = 3.0;
  auto self = scene.collision(kLeft, folded);
  REQUIRE(self);
  CHECK(self->first.rfind("left_", 0) == 0);
  CHECK(self->second.rfind("left_", 0) == 0);

  // At home the neighbouring pairs of the chain (link i and i+1, last link and gripper) touch at
  // their joints, yet the arm is free. (The upper arm and forearm capsules sit on either side of the
  // elbow, 7 mm apart, so that pair is the one that does not touch.)
  const ArmModel& arm = robot().arms[kLeft];
  std::vector<std::string> chain;
  for (const LinkCapsule& link : arm.links) chain.push_back(arm.joint_prefix + link.name);
  chain.push_back(arm.joint_prefix + "gripper");
  CHECK_FALSE(scene.collision(kLeft, arm.home));
  for (std::size_t i = 1; i < chain.size(); ++i) {
    INFO(chain[i - 1] << " and " << chain[i]);
    CHECK(scene.bodies_touch(chain[i - 1], chain[i]) == (chain[i] != arm.joint_prefix + "forearm_link"));
  }
  for (const Contact& contact : scene.all_contacts()) FAIL("reported at home: " << contact.describe());
}

TEST_CASE("collision: an attached object moves with the gripper and hits the table when lowered into it") {
  CollisionScene scene(robot());
  add_table(scene);
  const Eigen::Vector3d front = robot().arms[kLeft].base.translation() + Eigen::Vector3d(0, 0.3, 0);
  // A 10 cm box grasped 2 cm below its top (TCP z points down, so +z is below the TCP).
  scene.attach(kLeft, "box", Shape::box({0.1, 0.1, 0.1}), at({0, 0, 0.03}));
  REQUIRE(scene.held(kLeft) == std::string("box"));

  CHECK_FALSE(scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.20))));
  // TCP 6 cm above the table: the gripper clears it, the box's bottom is 2 cm into it.
  auto lowered = scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.06)));
  REQUIRE(lowered);
  CHECK(lowered->describe() == "box and table");
  // The box and the gripper touch where it is held; that is never reported.
  CHECK(scene.bodies_touch("box", "left_gripper"));

  // Released, it stays where it is as a fixed body: the arm that leaves it there is free of it.
  JointVector above = left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.20));
  scene.set_joints(kLeft, above);
  REQUIRE(scene.detach_to_fixed(kLeft) == std::string("box"));
  CHECK(scene.has_fixed("box"));
  CHECK_FALSE(scene.held(kLeft));
  CHECK_FALSE(scene.collision(kLeft, robot().arms[kLeft].home));
  // Going back down, the gripper now meets the box it let go.
  auto onto = scene.collision(kLeft, left_reaching(scene, front + Eigen::Vector3d(0, 0, 0.12)));
  REQUIRE(onto);
  CHECK(onto->describe() == "left_gripper and box");
}

TEST_CASE("planning: a straight line blocked by a wall stops short, RRT-Connect finds a detour") {
  CollisionScene scene(robot());
  add_table(scene);
  const Eigen::Vector3d base = robot().arms[kLeft].base.translation();
  const Eigen::Vector3d from = base + Eigen::Vector3d(-0.15, 0.25, 0.10), to = base + Eigen::Vector3d(0.15, 0.25, 0.10);
  // A wall 25 cm high between the two points, 1 cm from the table, well clear of both ends.
  scene.add_fixed("wall", Shape::box({0.04, 0.3, 0.25}), at(base + Eigen::Vector3d(0, 0.25, 0.135)));
  JointVector start = left_reaching(scene, from);
  REQUIRE_FALSE(scene.collision(kLeft, start));

  StraightLinePlanner line(scene, kLeft, StraightLineSettings{});
  StraightLineResult straight = line.plan(start, top_down_at(to));
  CHECK_FALSE(straight.complete());
  CHECK(straight.fraction < 0.6);
  REQUIRE(straight.contact);
  CHECK(straight.contact->second == "wall");
  CHECK_THAT(straight.failure, Catch::Contains("reached only") && Catch::Contains("wall"));

  std::vector<JointVector> goals = scene.arm(kLeft).inverse(top_down_at(to), start);
  REQUIRE_FALSE(goals.empty());
  TransferSettings settings;
  settings.seed = 3;
  // By default a free straight joint-space motion to one of the goal solutions comes first; here
  // one exists (the Cartesian line is blocked, a joint-space line to another solution is not).
  TransferResult direct = TransferPlanner(scene, kLeft, settings).plan(start, goals);
  REQUIRE(direct.status == TransferStatus::Solved);
  CHECK(direct.path.size() == 2);
  CHECK(direct.path.back() == goals[direct.goal]);
  CHECK(path_is_free(scene, kLeft, direct.path, settings.collision_resolution / 4));

  settings.direct_first = false;
  TransferPlanner transfer(scene, kLeft, settings);
  TransferResult detour = transfer.plan(start, goals);
  REQUIRE(detour.status == TransferStatus::Solved);
  CHECK(detour.failure.empty());
  CHECK(detour.path.size() >= 3);  // RRT-Connect's path, not the straight joint-space line
  CHECK(detour.path.front() == start);
  CHECK(detour.path.back() == goals[detour.goal]);
  CHECK((scene.arm(kLeft).tool_pose(detour.path.back()).translation() - to).norm() < 1e-9);
  CHECK(path_is_free(scene, kLeft, detour.path, settings.collision_resolution / 4));

  // The same seed plans the same path.
  TransferResult again = TransferPlanner(scene, kLeft, settings).plan(start, goals);
  REQUIRE(again.path.size() == detour.path.size());
  for (std::size_t i = 0; i < again.path.size(); ++i) CHECK(again.path[i] == detour.path[i]);
}

TEST_CASE("planning: an unreachable pose has no IK solution, a goal inside an obstacle names both bodies") {
  CollisionScene scene(robot());
  add_table(scene);
  const Eigen::Vector3d base = robot().arms[kLeft].base.translation();
  // 90 cm away: beyond the UR3e's 500 mm reach.
  CHECK(scene.arm(kLeft).inverse(top_down_at(base + Eigen::Vector3d(0.9, 0, 0.1)), robot().arms[kLeft].home).empty());

  const Eigen::Vector3d inside = base + Eigen::Vector3d(0, 0.3, 0.10);
  JointVector goal = left_reaching(scene, inside);
  scene.add_fixed("crate", Shape::box({0.2, 0.2, 0.3}), at(inside));
  TransferPlanner transfer(scene, kLeft, TransferSettings{});
  TransferResult result = transfer.plan(robot().arms[kLeft].home, {goal});
  CHECK(result.status == TransferStatus::GoalInCollision);
  REQUIRE(result.contact);
  CHECK(result.contact->second == "crate");
  CHECK_THAT(result.failure, Catch::StartsWith("goal in collision: left_") && Catch::Contains("and crate touch"));

  // The start inside it instead.
  TransferResult stuck = transfer.plan(goal, {robot().arms[kLeft].home});
  CHECK(stuck.status == TransferStatus::StartInCollision);
  CHECK_THAT(stuck.failure, Catch::StartsWith("start in collision: left_") && Catch::Contains("and crate touch"));
}
