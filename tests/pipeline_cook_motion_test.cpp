// cook's motion loop: every robot segment is motion-planned as it is planned, and a step without a
// motion is fed back to the task planner as a refusal. A tomato on the Workspace (which, by region,
// both hands reach) put on the cutting board: where only the right arm reaches it, the first plan's
// left hand has no motion and the re-plan takes the right hand; where no arm reaches it, no round
// moves it and the unit becomes a human step naming the failure. --no-motion and a kitchen without
// geometry plan the robot's part without motions, and say so.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/pipeline/cook.h"
#include "planner/task/motion_library.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using nlohmann::json;
using test::contains;
using test::quoted;
using test::run_foonkb;

namespace {

// One unit: the whole tomato put on the empty cutting board.
constexpr const char* kTomatoOnBoard =
    "O1\ttomato\t0\nS1\twhole\nO2\tcutting board\t0\nS2\tempty\n"
    "M1\tpick-and-place\t0:01\t0:05\n"
    "O1\ttomato\t0\nS3\ton\t[cutting board]\nO2\tcutting board\t0\nS4\tcontains\t{tomato}\n//\n";
const std::vector<std::string> kBoardWithTomato = {"contains{tomato}"};

// The arms' bases stand at x = -0.3 (left) and 0.3 (right), y = 0.12; a UR3e reaches about 0.5 m.
// The tomato at (0.22, 0.50) is 0.39 m from the right base and 0.64 m from the left one; at
// (0, 0.61) it is 0.57 m from both. The cutting board lies between them, near the right arm.
json tomato_kitchen(double tomato_x, double tomato_y, bool geometry = true) {
  json kitchen = {
      {"name", "tomato kitchen"},
      {"regions", json::array({{{"name", "Left storage"}, {"center", {-0.48, 0.36, 0.005}}, {"size", {0.36, 0.56, 0.01}}},
                               {{"name", "Right storage"}, {"center", {0.5, 0.38, 0.005}}, {"size", {0.4, 0.6, 0.01}}},
                               {{"name", "Workspace"}, {"center", {0.0, 0.35, 0.005}}, {"size", {0.58, 0.6, 0.01}}}})},
      {"hands", json::array({{{"name", "Left hand"}, {"arm", "left"}, {"holding", "empty"}, {"reaches", {"Left storage", "Workspace"}}},
                             {{"name", "Right hand"}, {"arm", "right"}, {"holding", "empty"}, {"reaches", {"Right storage", "Workspace"}}}})},
      {"objects",
       json::array({{{"name", "tomato"}, {"type", "ingredient"}, {"place", "Workspace"}, {"status", "whole"},
                     {"geometry", {{"shape", "cylinder"}, {"radius", 0.035}, {"height", 0.06}}},
                     {"position", {tomato_x, tomato_y, 0.01}}},
                    {{"name", "cutting board"}, {"type", "container"}, {"use", "cut on"}, {"place", "Workspace"},
                     {"geometry", {{"shape", "box"}, {"size", {0.3, 0.12, 0.02}}}}, {"position", {0.12, 0.3, 0.01}}}})}};
  if (!geometry) {
    for (json& region : kitchen["regions"]) {
      region.erase("center");
      region.erase("size");
    }
    for (json& object : kitchen["objects"]) {
      object.erase("geometry");
      object.erase("position");
    }
  }
  return kitchen;
}

struct TomatoDish {
  std::filesystem::path folder, database, kitchen;
  TomatoDish(const std::string& name, const json& kitchen_document)
      : folder(test::scratch_folder("pipeline_cook_motion/" + name)), database(folder / "kb.db") {
    const auto recipe = test::write_scratch_file("pipeline_cook_motion/" + name + "/tomato.txt", kTomatoOnBoard);
    const test::CommandResult imported = run_foonkb(folder, "import " + quoted(recipe.string()), database.string());
    INFO(imported.output);
    REQUIRE(imported.exit_code == 0);
    kitchen = test::write_scratch_file("pipeline_cook_motion/" + name + "/kitchen.json", kitchen_document.dump(1));
  }
  pipeline::CookReport cook(bool motion = true) const {
    pipeline::CookRequest request;
    request.dish.goal = "cutting board";
    request.dish.states = kBoardWithTomato;
    request.environment = kitchen;
    request.out = folder / "script.json";
    request.merge = false;
    request.motion = motion;
    pipeline::ProgressLog progress;
    return pipeline::cook(request, database, progress);
  }
  std::string cook_command(const std::string& flags) const {
    const test::CommandResult result =
        run_foonkb(folder,
                   "cook --goal 'cutting board' --state 'contains{tomato}' --env " + quoted(kitchen.string()) +
                       " --out script.json --no-merge " + flags,
                   database.string());
    INFO(result.output);
    CHECK(result.exit_code == 0);
    return result.output;
  }
  json script() const {
    std::ifstream file(folder / "script.json");
    return json::parse(file);
  }
};

}  // namespace

TEST_CASE("cook: the first plan's hand has no motion for the tomato, and the re-plan gives it to the other hand") {
  const TomatoDish dish("other_hand", tomato_kitchen(0.22, 0.50));
  const pipeline::CookReport report = dish.cook();
  REQUIRE(report.steps.size() == 1);
  const pipeline::CookStep& step = report.steps[0];
  REQUIRE(step.by_robot);
  CHECK(report.motion_planned);
  // The first plan picked the tomato with the left hand, whose arm does not reach it: that failure
  // went back to the task planner, once.
  REQUIRE(report.fed_back.size() == 1);
  CHECK(contains(report.fed_back[0], "Left hand"));
  CHECK(report.motion_rounds == 1);
  // The re-plan: the right hand picks it off the Workspace and puts it on the board, each with a motion.
  REQUIRE(step.actions.size() == 2);
  CHECK(step.actions[0].motion == "Pick");
  CHECK(*step.actions[0].argument("object") == "tomato");
  CHECK(*step.actions[0].argument("hand") == "Right hand");
  CHECK(step.actions[1].motion == "Place");
  CHECK(*step.actions[1].argument("location") == "cutting board");
  REQUIRE(step.motions.size() == 2);
  for (const pipeline::ActionMotion& motion : step.motions) {
    INFO(motion.failure);
    CHECK(motion.planned);
    CHECK(motion.solved);
  }
  CHECK(report.moved_actions == 2);
  CHECK(report.no_motion_units == 0);
  // The script says it per action.
  const json script = dish.script();
  CHECK(script["motion_planned"] == true);
  CHECK(script["motion_rounds"] == 1);
  CHECK(script["steps"][0]["actions"][0]["has_motion"] == true);
  CHECK(script["steps"][0]["actions"][1]["has_motion"] == true);

  // The refusal the failure became: the task level keeps the left hand off the tomato there, and the
  // validator names the motion failure.
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  task::Environment kitchen = task::Environment::load(dish.kitchen, library);
  kitchen.refusals.push_back(task::MotionRefusal{"Left hand", "Pick", "tomato", "Workspace", report.fed_back[0]});
  const task::World world(library, kitchen);
  const task::ValidationResult left =
      task::Validator(world).validate(task::Plan{"tomato", {task::PlanStep{"Pick", {{"object", "tomato"}, {"hand", "Left hand"}, {"location", "Workspace"}}}}});
  REQUIRE_FALSE(left.ok());
  CHECK(contains(task::feedback_text(*left.failure), "Left hand cannot Pick tomato with Workspace there: no motion"));
  CHECK(task::Validator(world).validate(task::Plan{"tomato", step.actions}).ok());
}

TEST_CASE("cook: a unit that no round can move becomes a human step naming the motion failure") {
  const TomatoDish dish("no_arm", tomato_kitchen(0.0, 0.61));
  const pipeline::CookReport report = dish.cook();
  REQUIRE(report.steps.size() == 1);
  const pipeline::CookStep& step = report.steps[0];
  // Left hand, then right hand: no motion for either; with both refused no plan is left.
  CHECK(report.fed_back.size() == 2);
  CHECK(report.motion_rounds == 2);
  CHECK_FALSE(step.by_robot);
  CHECK(step.for_lack_of_motion);
  CHECK(step.reason.starts_with("no motion: "));
  CHECK(contains(step.reason, "tomato"));
  CHECK(step.actions.empty());
  CHECK(report.robot_units == 0);
  CHECK(report.human_units == 1);
  CHECK(report.no_motion_units == 1);
  const json script = dish.script();
  CHECK(script["steps"][0]["by"] == "human");
  CHECK(contains(script["steps"][0]["reason"].get<std::string>(), "no motion: "));
  CHECK(script["no_motion_units"] == 1);

  // The command line prints it; with --no-motion the robot keeps the unit, planned and validated only.
  const std::string moved = dish.cook_command("");
  CHECK(contains(moved, "human (no motion: "));
  CHECK(contains(moved, "motion: 0 of 0 actions moved; re-planning rounds: 2; units handed to a human for lack of a motion: 1"));
  const std::string unmoved = dish.cook_command("--no-motion");
  CHECK(contains(unmoved, "robot, 2 actions\n"));
  CHECK_FALSE(contains(unmoved, "motion: "));
  const json unmoved_script = dish.script();
  CHECK(unmoved_script["motion_planned"] == false);
  CHECK(unmoved_script["steps"][0]["by"] == "robot");
  CHECK_FALSE(unmoved_script["steps"][0]["actions"][0].contains("has_motion"));
  const pipeline::CookReport no_motion = dish.cook(false);
  REQUIRE(no_motion.steps[0].motions.size() == 2);
  CHECK_FALSE(no_motion.steps[0].motions[0].planned);
  CHECK(no_motion.fed_back.empty());
}

TEST_CASE("cook: a kitchen without geometry is planned and validated, with a note that no motion was planned") {
  const TomatoDish dish("no_geometry", tomato_kitchen(0.0, 0.61, false));
  const pipeline::CookReport report = dish.cook();
  REQUIRE(report.steps.size() == 1);
  CHECK(report.steps[0].by_robot);
  CHECK(report.steps[0].actions.size() == 2);
  CHECK_FALSE(report.motion_planned);
  CHECK(report.moved_actions == 0);
  for (const pipeline::ActionMotion& motion : report.steps[0].motions) CHECK_FALSE(motion.planned);
  CHECK(std::any_of(report.notes.begin(), report.notes.end(),
                    [](const std::string& note) { return contains(note, "has no geometry: no motion planned"); }));
  CHECK(dish.script()["motion_planned"] == false);
}
