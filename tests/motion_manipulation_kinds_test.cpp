// Motions plan by the manipulation kind their library entry declares, not by their names: a motion
// the shipped library lacks (Chop, Cut's conditions and effects under another name, declared as a
// cut) is planned by the offline task planner and gets a motion for every step from the motion
// planner; a library whose manipulation is missing or of an unknown kind is refused at its file and
// JSON path.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "planner/motion/motion_planner.h"
#include "planner/task/json_input.h"
#include "planner/task/offline_planner.h"
#include "src/model/error.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using nlohmann::json;

namespace {

json shipped_library() { return read_json_file(test::motion_library_file()); }

json& motion_named(json& library, const std::string& name) {
  json& motions = library["motions"];
  auto found = std::find_if(motions.begin(), motions.end(), [&](const json& motion) { return motion["name"] == name; });
  INFO("motion " << name);
  REQUIRE(found != motions.end());
  return *found;
}

// Writes `library` to a scratch file and returns its path.
std::string write_library(const json& library, const std::string& name) {
  return test::write_scratch_file("motion/" + name, library.dump(1)).string();
}

// Writes `library` as `name`, loads it, checks that it is refused as bad input at that file and the
// JSON path `field`, and returns the error for its message.
Error refusal_at(const json& library, const std::string& name, const std::string& field) {
  const std::string file = write_library(library, name);
  try {
    task::MotionLibrary::load(file);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == file);
    CHECK(error.where().field == field);
    return error;
  }
  FAIL("the library loaded: " << file);
  return Error(ErrorKind::Failed, "the library loaded");
}

}  // namespace

TEST_CASE("a motion the shipped library lacks, declared with Cut's kind, plans at the task and the motion level") {
  json document = shipped_library();
  motion_named(document, "Cut")["name"] = "Chop";
  const task::MotionLibrary library = task::MotionLibrary::load(write_library(document, "chop_library.json"));
  REQUIRE(library.find_motion("Cut") == nullptr);
  REQUIRE(library.find_motion("Chop")->manipulation.kind == task::ManipulationKind::Cut);

  const task::Environment environment = task::Environment::load(test::environment_file(), library);
  const task::World world(library, environment);
  const task::Targets targets = task::Targets::load(test::targets_file("onion_salad"), library);
  const task::PlanResult planned = task::OfflinePlanner(world, targets).plan();
  INFO(planned.reason);
  REQUIRE(planned.solved());
  const auto chops = std::count_if(planned.plan.steps.begin(), planned.plan.steps.end(),
                                   [](const task::PlanStep& step) { return step.motion == "Chop"; });
  CHECK(chops == 1);  // the onion, cut in the salad's first scene

  const motion::RobotModel robot = motion::load_robot_model(motion::default_robot_model_path());
  const motion::MotionPlanner planner(robot, library, environment, motion::StepPlannerSettings{});
  const motion::PlanMotions motions = planner.plan(planned.plan);
  REQUIRE(motions.steps.size() == planned.plan.steps.size());
  for (const motion::StepMotion& step : motions.steps) {
    INFO("step " << step.step + 1 << " " << step.name << ": " << step.failure);
    CHECK(step.solved);
    if (step.motion != "Chop") continue;
    // Planned as a cut: the held knife strokes down to the board it may touch, and back up.
    REQUIRE(step.phases.size() == 4);
    CHECK(step.phases[1].name == "stroke down");
    CHECK(step.phases[2].name == "stroke up");
    CHECK(std::find(step.phases[1].allowed_contacts.begin(), step.phases[1].allowed_contacts.end(),
                    std::pair<std::string, std::string>{"knife", "cutting board"}) != step.phases[1].allowed_contacts.end());
  }
  CHECK(motions.solved());
}

TEST_CASE("a motion library whose manipulation is missing, of an unknown kind or with a wrong role is refused at its file and path") {
  json document = shipped_library();
  SECTION("an unknown kind") {
    motion_named(document, "Cut")["manipulation"]["kind"] = "chop";
    const Error error = refusal_at(document, "unknown_kind_library.json", "/motions/3/manipulation/kind");
    CHECK_THAT(error.message(), Catch::Contains("\"chop\""));
  }
  SECTION("no manipulation") {
    motion_named(document, "Mix").erase("manipulation");
    const Error error = refusal_at(document, "no_manipulation_library.json", "/motions/4/manipulation");
    CHECK_THAT(error.message(), Catch::Contains("required property is missing"));
  }
  SECTION("a stir given a location") {
    motion_named(document, "Cook")["manipulation"]["location"] = "?machine";
    const Error error = refusal_at(document, "stir_location_library.json", "/motions/5/manipulation/location");
    CHECK(error.message() == "a stir manipulation takes no location");
  }
  SECTION("a role played by a variable of the wrong type") {
    motion_named(document, "Pick")["manipulation"]["hand"] = "?object";
    const Error error = refusal_at(document, "wrong_role_library.json", "/motions/0/manipulation/hand");
    CHECK_THAT(error.message(), Catch::Contains("?object may be bound to things that cannot be the hand"));
  }
}

TEST_CASE("a press moves the empty gripper down onto the machine and back: Turn on and Turn off of the stove") {
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  REQUIRE(library.find_motion("Turn on")->manipulation.kind == task::ManipulationKind::Press);
  const task::Environment environment = task::Environment::load(test::environment_file(), library);
  const task::Plan plan = task::parse_plan_text("Turn on | stove | Left hand\nTurn off | stove | Right hand\n", "press_plan", library);
  const motion::RobotModel robot = motion::load_robot_model(motion::default_robot_model_path());
  const motion::MotionPlanner planner(robot, library, environment, motion::StepPlannerSettings{});
  const motion::PlanMotions motions = planner.plan(plan);
  REQUIRE(motions.steps.size() == 2);
  for (const motion::StepMotion& step : motions.steps) {
    INFO("step " << step.step + 1 << " " << step.name << ": " << step.failure);
    REQUIRE(step.solved);
    // Transfer, press, release, return: the gripper may touch the stove on the way down only.
    REQUIRE(step.phases.size() == 4);
    CHECK(step.phases[1].name == "press");
    CHECK(step.phases[1].straight_line);
    CHECK(step.phases[2].name == "release");
    CHECK(step.phases[1].attach_after.empty());
    bool touches_stove = false;
    for (const auto& [first, second] : step.phases[1].allowed_contacts) touches_stove = touches_stove || second == "stove";
    CHECK(touches_stove);
  }
  CHECK(motions.steps[0].arm != motions.steps[1].arm);
}

TEST_CASE("a scoop moves the contents of the scooped container, which the hand does not hold, as the validator does") {
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  json kitchen = read_json_file(test::environment_file());
  kitchen["objects"].push_back({{"name", "ladle"}, {"type", "tool"}, {"use", "scoop"}, {"place", "Left storage"},
                                {"geometry", {{"shape", "box"}, {"size", {0.2, 0.04, 0.03}}}}});
  const task::Environment environment = task::Environment::parse(kitchen, "kitchen with a ladle", library);
  const task::Plan plan = task::parse_plan_text(
      "Pick | ladle | Left hand | Left storage\nScoop | rice bowl | Left hand | ladle | cutting board\n", "scoop_plan", library);
  const motion::RobotModel robot = motion::load_robot_model(motion::default_robot_model_path());
  const motion::MotionPlanner planner(robot, library, environment, motion::StepPlannerSettings{});
  // The planner checks after every step that the solid kitchen has each thing where the validator
  // has it: the rice on the cutting board, not left in the rice bowl.
  const motion::PlanMotions motions = planner.plan(plan);
  REQUIRE(motions.steps.size() == 2);
  for (const motion::StepMotion& step : motions.steps) {
    INFO("step " << step.step + 1 << " " << step.name << ": " << step.failure);
    CHECK(step.solved);
  }
}
