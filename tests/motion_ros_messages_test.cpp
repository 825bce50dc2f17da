// foonkb motion's trajectory files as ROS tools load them: every message (all joints, and one per arm
// with --per-arm, in both ROS versions' time fields) loads into Debian's ROS message classes
// (python3-trajectory-msgs, through tests/support/load_ros_trajectories.py); the segments are a file
// of their own; the minimum point spacing is a setting.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "planner/motion/trajectory.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/skip.h"

using namespace foonkb;
using namespace foonkb::motion;
using test::quoted;
using test::read_json;
using nlohmann::json;

namespace {

const std::string kOnionSaladPlan = test::source_file("tests/support/motion_onion_salad_plan.txt").string();

test::CommandResult run_motion(const std::string& arguments) {
  return test::run_shell(quoted(test::foonkb_binary().string()) + " motion --env " +
                         quoted(test::environment_file().string()) + " --plan " + quoted(kOnionSaladPlan) + " --seed 1 " +
                         arguments);
}

// The shortest time between two neighbouring points of a message file.
double closest_points(const std::filesystem::path& file) {
  const JointTrajectory trajectory = trajectory_from_json(read_json(file), file.string());
  double closest = 1e9;
  for (std::size_t p = 1; p < trajectory.points.size(); ++p)
    closest = std::min(closest, trajectory.points[p].time - trajectory.points[p - 1].time);
  return closest;
}

}  // namespace

TEST_CASE("motion --per-arm: each message loads into the ROS message classes, in both ROS versions") {
  const auto folder = test::scratch_folder("motion_ros_messages");
  const auto ros2 = folder / "salad.traj.json", ros1 = folder / "salad.ros1.traj.json";
  const auto first = run_motion("--out " + quoted(ros2.string()) + " --per-arm");
  INFO(first.output);
  REQUIRE(first.exit_code == 0);
  const auto second = run_motion("--out " + quoted(ros1.string()) + " --per-arm --ros 1");
  INFO(second.output);
  REQUIRE(second.exit_code == 0);

  const json message = read_json(ros2);
  CHECK(message["header"]["stamp"] == json({{"sec", 0}, {"nanosec", 0}}));
  CHECK(message["header"]["frame_id"] == "world");
  CHECK_FALSE(message.contains("segments"));
  CHECK(message["points"][1]["time_from_start"].contains("nanosec"));
  CHECK(read_json(ros1)["points"][1]["time_from_start"].contains("nsecs"));
  const json left = read_json(folder / "salad.traj.left.json"), right = read_json(folder / "salad.traj.right.json");
  REQUIRE(left["joint_names"].size() == 6);
  CHECK(left["joint_names"][0] == "left_shoulder_pan_joint");
  CHECK(right["joint_names"][5] == "right_wrist_3_joint");
  CHECK(left["points"].size() == message["points"].size());
  CHECK(left["points"][7]["positions"][2] == message["points"][7]["positions"][2]);
  CHECK(right["points"][7]["velocities"][0] == message["points"][7]["velocities"][6]);

  // The segments beside the message, read back with it.
  JointTrajectory trajectory = trajectory_from_json(message, ros2.string());
  read_trajectory_segments(read_json(folder / "salad.traj.segments.json"), "salad.traj.segments.json", trajectory);
  CHECK(trajectory.segments.size() > 5);
  CHECK(trajectory_from_json(read_json(ros1), ros1.string()).points.back().time == Approx(trajectory.points.back().time));

  std::string files;
  for (const char* name : {"salad.traj.json", "salad.traj.left.json", "salad.traj.right.json", "salad.ros1.traj.json",
                           "salad.ros1.traj.left.json", "salad.ros1.traj.right.json"})
    files += " " + quoted((folder / name).string());
  const auto loaded = test::run_shell("/usr/bin/python3 " + quoted(test::source_file("tests/support/load_ros_trajectories.py").string()) + files);
  INFO(loaded.output);
  if (loaded.exit_code == 77 || !std::filesystem::exists("/usr/bin/python3"))
    test::skip_test("the ROS message classes are not installed (apt-get install python3-trajectory-msgs)");
  CHECK(loaded.exit_code == 0);
  CHECK(test::contains(loaded.output, "salad.traj.json: ROS 2, 12 joints"));
  CHECK(test::contains(loaded.output, "salad.ros1.traj.left.json: ROS 1, 6 joints"));
}

TEST_CASE("motion --min-point-spacing: no two points closer than the setting (8 ms by default)") {
  const auto folder = test::scratch_folder("motion_point_spacing");
  const auto standard = folder / "standard.json", wide = folder / "wide.json";
  REQUIRE(run_motion("--out " + quoted(standard.string())).exit_code == 0);
  REQUIRE(run_motion("--out " + quoted(wide.string()) + " --min-point-spacing 0.05").exit_code == 0);
  CHECK(closest_points(standard) >= 0.008 - 1e-9);
  CHECK(closest_points(standard) < 0.05);
  CHECK(closest_points(wide) >= 0.05 - 1e-9);
  const auto refused = run_motion("--out " + quoted((folder / "bad.json").string()) + " --min-point-spacing -1");
  CHECK(refused.exit_code != 0);
  CHECK_FALSE(std::filesystem::exists(folder / "bad.json"));
}
