// foonkb view through the binary, its page opened in a real headless browser (Debian's chromium,
// driven by puppeteer-core from the viewer's npm packages: tests/support/browse_page.cjs): the page
// loads with no console error and asks the network for nothing; a recipe's graph has the object and
// motion nodes counted by hand; the universe is drawn as a chosen node's neighbourhood only; a plan's
// timeline has each hand's steps and a cook script's human steps; the arms' joint angles at a chosen
// time are the trajectory file's, interpolated as a ROS controller does, and each tool stands where
// the motion planner's kinematics puts it. Skipped without chromium, node or the viewer's packages.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "planner/motion/arm.h"
#include "planner/motion/robot_model.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/skip.h"

using namespace foonkb;
using nlohmann::json;
using test::quoted;

namespace {

std::filesystem::path chromium() {
  const char* named = std::getenv("CHROMIUM");
  return named && *named ? named : "/usr/bin/chromium";
}

void require_browser() {
  if (!std::filesystem::exists(chromium())) test::skip_test("no chromium at " + chromium().string() + " (scripts/setup installs it)");
  if (test::run_shell("command -v node").exit_code != 0) test::skip_test("no node (scripts/setup installs nodejs)");
  if (!std::filesystem::exists(test::source_file("exporters/viewer/node_modules/puppeteer-core")))
    test::skip_test("no puppeteer-core in exporters/viewer/node_modules (scripts/setup runs npm ci there)");
}

// Runs foonkb view with `arguments` in `folder` and returns the page it wrote.
std::filesystem::path write_page(const std::filesystem::path& folder, const std::string& arguments,
                                 const std::string& database = "") {
  const std::filesystem::path page = folder / "page.html";
  const test::CommandResult written = test::run_foonkb(folder, "view " + arguments + " --out " + quoted(page.string()), database);
  INFO(written.output);
  if (written.exit_code == 5) test::skip_test("this build has no browser viewer (configured without exporters/viewer/node_modules)");
  REQUIRE(written.exit_code == 0);
  return page;
}

// The value of the JavaScript `expression` in the loaded page; no console error, no network request.
json browse(const std::filesystem::path& page, const std::string& expression) {
  const test::CommandResult browsed = test::run_shell("node " + quoted(test::source_file("tests/support/browse_page.cjs").string()) +
                                                      " " + quoted(page.string()) + " " + quoted(expression) + " 2>&1");
  INFO(browsed.output);
  REQUIRE(browsed.exit_code == 0);
  json report;
  std::istringstream lines(browsed.output);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line.front() == '{') report = json::parse(line);
  REQUIRE(report.is_object());
  CHECK(report["errors"] == json::array());
  CHECK(report["requests"] == json::array());
  return report["result"];
}

std::string imported_database(const std::filesystem::path& folder, const std::vector<std::string>& recipes) {
  const std::string database = (folder / "kb.db").string();
  for (const std::string& recipe : recipes) {
    const test::CommandResult imported =
        test::run_foonkb(folder, "import " + quoted(test::project_recipe(recipe).string()), database);
    INFO(imported.output);
    REQUIRE(imported.exit_code == 0);
  }
  return database;
}

double seconds(const json& duration) {
  return duration.contains("sec") ? duration["sec"].get<double>() + duration["nanosec"].get<double>() * 1e-9
                                  : duration["secs"].get<double>() + duration["nsecs"].get<double>() * 1e-9;
}

}  // namespace

TEST_CASE("a recipe as a FOON graph with every object and motion node, searchable, from a page that needs no network") {
  require_browser();
  const auto folder = test::scratch_folder("view/recipe");
  const std::string database = imported_database(folder, {"peanut_butter_sandwich"});
  const auto page = write_page(folder, "--recipe peanut_butter_sandwich", database);
  // Counted by hand from data/foon/peanut_butter_sandwich.txt: 3 units; 9 distinct object nodes
  // (bread sliced; plate empty; plate contains{bread}; bread sliced on[plate]; jar contains{peanut
  // butter}; peanut butter in[jar]; knife clean; bread sliced contains{peanut butter} on[plate];
  // sandwich contains{peanut butter} on[plate]); 4 + 5 + 3 edges. "peanut butter" is in 4 of them.
  const json drawn = browse(page, "({nodes: foonkbViewer.nodeCount(), objects: foonkbViewer.objectNodeCount(),"
                                  " motions: foonkbViewer.motionNodeCount(), edges: foonkbViewer.edgeCount(),"
                                  " matches: foonkbViewer.search(\"peanut butter\"), parts: foonkbViewer.parts()})");
  CHECK(drawn["objects"] == 9);
  CHECK(drawn["motions"] == 3);
  CHECK(drawn["nodes"] == 12);
  CHECK(drawn["edges"] == 12);
  CHECK(drawn["matches"] == 4);
  CHECK(drawn["parts"] == json::array({"graph"}));
  // Self-contained: no script or style from elsewhere.
  const std::string html = test::read_file(page);
  CHECK(html.find("<script src") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
}

TEST_CASE("the universe as a search and the neighbourhood of the chosen node, never the whole graph") {
  require_browser();
  const auto folder = test::scratch_folder("view/universe");
  const std::string database = imported_database(folder, {"peanut_butter_sandwich", "scrambled_eggs", "gyudon"});
  const auto page = write_page(folder, "--universe", database);
  // From the sandwich: its unit (1 step), that unit's inputs (2: the spread bread and the sliced
  // bread), the units that make and use those (3: spread, the first pick-and-place).
  const json drawn = browse(page, "(() => { const v = foonkbViewer;"
                                  " const sandwich = v.findNodes(\"sandwich\").filter((n) => n.kind === \"object\");"
                                  " const opening = v.nodeCount();"
                                  " return {total: v.universeNodeCount(), opening, found: sandwich.length,"
                                  " k1: v.showNeighbourhood(sandwich[0].id, 1), k2: v.showNeighbourhood(sandwich[0].id, 2),"
                                  " k3: v.showNeighbourhood(sandwich[0].id, 3), drawn: v.nodeCount()}; })()");
  CHECK(drawn["found"] == 1);
  CHECK(drawn["k1"] == 2);
  CHECK(drawn["k2"] == 4);
  CHECK(drawn["k3"] == 6);
  CHECK(drawn["drawn"] == 6);
  CHECK(drawn["opening"].get<int>() < drawn["total"].get<int>());
  CHECK(drawn["total"].get<int>() > 40);
}

TEST_CASE("a plan as a timeline per hand, and a cook script's human steps in a lane of their own") {
  require_browser();
  const auto folder = test::scratch_folder("view/timeline");
  const auto plan = test::write_file(folder / "plan.json", R"({"recipe": "gyudon", "steps": [
    {"motion": "Pick", "object": "frying pan", "hand": "Right hand", "location": "Right storage", "scene": 2},
    {"motion": "Place", "object": "frying pan", "hand": "Right hand", "location": "stove", "scene": 2},
    {"motion": "Pick", "object": "meat tray", "hand": "Left hand", "location": "Left storage", "scene": 3},
    {"motion": "Pour", "object": "meat tray", "hand": "Left hand", "to": "frying pan", "scene": 3},
    {"motion": "Place", "object": "meat tray", "hand": "Left hand", "location": "Left storage", "scene": 3}]})");
  const json lanes = browse(write_page(folder, "--plan " + quoted(plan.string())), "foonkbViewer.timeline()");
  CHECK(lanes == json({{"Left hand", {"Pick meat tray, Left storage", "Pour meat tray, frying pan", "Place meat tray, Left storage"}},
                       {"Right hand", {"Pick frying pan, Right storage", "Place frying pan, stove"}}}));

  const auto script = test::write_file(folder / "script.json", R"({"recipe": "cook sandwich in sandwich kitchen",
    "goal": "sandwich", "units": 2, "robot_units": 1, "human_units": 1, "steps": [
    {"unit": 1, "unit_id": 7, "motion": "slice", "origin": "recipe line 3", "by": "human", "foon": "...",
     "reason": "no robot motion slices bread"},
    {"unit": 2, "unit_id": 8, "motion": "pick-and-place", "origin": "recipe line 9", "by": "robot", "foon": "...",
     "robot_motions": ["Pick", "Place"], "actions": [
       {"motion": "Pick", "object": "bread", "hand": "Left hand", "location": "Left storage"},
       {"motion": "Place", "object": "bread", "hand": "Left hand", "location": "plate"}]}]})");
  const json cooked = browse(write_page(folder, "--plan " + quoted(script.string())), "foonkbViewer.timeline()");
  CHECK(cooked == json({{"Left hand", {"Pick bread, Left storage", "Place bread, plate"}}, {"human", {"slice"}}}));
}

TEST_CASE("a trajectory of foonkb motion as the two arms in 3D, the joints at a chosen time the file's") {
  require_browser();
  const auto folder = test::scratch_folder("view/trajectory");
  const auto plan = test::write_file(folder / "plan.txt",
                                     "Pick | frying pan | Right hand | Right storage\n"
                                     "Place | frying pan | Right hand | stove\n"
                                     "Pick | meat tray | Left hand | Left storage\n");
  const auto trajectory = folder / "plan.traj.json";
  const test::CommandResult moved = test::run_shell(
      quoted(test::foonkb_binary().string()) + " motion --plan " + quoted(plan.string()) + " --env " +
      quoted(test::environment_file().string()) + " --seed 1 --out " + quoted(trajectory.string()));
  INFO(moved.output);
  REQUIRE(moved.exit_code == 0);
  const json message = test::read_json(trajectory);
  const json& points = message["points"];
  REQUIRE(points.size() > 20);

  // A point's own time, and a time between two points where the joints move: the controller's
  // cubic through the two points' positions and velocities.
  const size_t k = points.size() / 2;
  const double t0 = seconds(points[k]["time_from_start"]), t1 = seconds(points[k + 1]["time_from_start"]);
  const double between = t0 + 0.3 * (t1 - t0);
  std::ostringstream expression;
  expression.precision(17);
  expression << "({names: foonkbViewer.jointNames(), at_point: foonkbViewer.jointsAt(" << t0 << "), between: foonkbViewer.jointsAt("
             << between << "), duration: foonkbViewer.duration(), left: foonkbViewer.toolPositionAt(\"left\", " << between
             << "), right: foonkbViewer.toolPositionAt(\"right\", " << between << "), webgl: foonkbViewer.webgl(),"
             << " shown: (foonkbViewer.setTime(" << between << "), foonkbViewer.time())})";
  const auto page = write_page(folder, "--trajectory " + quoted(trajectory.string()) + " --env " + quoted(test::environment_file().string()));
  const json shown = browse(page, expression.str());
  CHECK(shown["names"] == message["joint_names"]);
  CHECK(shown["webgl"] == true);
  CHECK(shown["shown"].get<double>() == Approx(between));
  CHECK(shown["duration"].get<double>() == Approx(seconds(points.back()["time_from_start"])).margin(1e-9));

  const double h = t1 - t0, s = (between - t0) / h;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
               h11 = s * s * s - s * s;
  motion::JointVector left{}, right{};
  double largest_change = 0;
  for (size_t j = 0; j < message["joint_names"].size(); ++j) {
    const std::string name = message["joint_names"][j];
    INFO(name);
    const double p0 = points[k]["positions"][j], p1 = points[k + 1]["positions"][j];
    const double v0 = points[k]["velocities"][j], v1 = points[k + 1]["velocities"][j];
    const double expected = h00 * p0 + h10 * h * v0 + h01 * p1 + h11 * h * v1;
    CHECK(shown["at_point"][name].get<double>() == Approx(p0).margin(1e-12));
    CHECK(shown["between"][name].get<double>() == Approx(expected).margin(1e-9));
    largest_change = std::max(largest_change, std::abs(p1 - p0));
    (j < 6 ? left : right)[j % 6] = expected;
  }
  CHECK(largest_change > 1e-4);  // the chosen interval moves, so the interpolation is tested

  const motion::RobotModel robot = motion::load_robot_model(test::robot_file());
  for (const auto& [arm, joints, drawn] : {std::tuple{0, left, shown["left"]}, std::tuple{1, right, shown["right"]}}) {
    const Eigen::Vector3d tool = motion::Arm(robot.arms[arm]).tool_pose(joints).translation();
    for (int axis = 0; axis < 3; ++axis) CHECK(drawn[axis].get<double>() == Approx(tool[axis]).margin(1e-9));
  }
}

TEST_CASE("nothing to show is a usage error, bad input names the file and field, and nothing is written") {
  const auto folder = test::scratch_folder("view/errors");
  const auto page = folder / "page.html";
  const auto run = [&](const std::string& arguments) {
    return test::run_foonkb(folder, "view " + arguments + " --out " + quoted(page.string()));
  };
  const auto bad = test::write_file(folder / "bad.traj.json", R"({"joint_names": ["a"], "points": [{"positions": [1, 2]}]})");
  const test::CommandResult refused = run("--trajectory " + quoted(bad.string()));
  if (refused.exit_code == 5) test::skip_test("this build has no browser viewer");
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.output, Catch::Contains("bad.traj.json") && Catch::Contains("/points/0/positions"));
  const test::CommandResult nothing = run("");
  CHECK(nothing.exit_code == 1);
  CHECK_THAT(nothing.output, Catch::Contains("name what to view"));
  CHECK(run("--plan " + quoted((folder / "missing.json").string())).exit_code == 3);
  CHECK_FALSE(std::filesystem::exists(page));
}
