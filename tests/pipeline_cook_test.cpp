// cook and kitchen through the pipeline library and the command line: the corpus peanut butter and
// jelly sandwich checked by hand, a motion the grounding map sends to the human (its effect applied
// as if done, so the robot's next plan starts from it), a liquid that must be poured, and bad inputs
// (an unknown goal, a kitchen missing a tree input, a motion the map cannot ground) with their exit
// codes, messages and an unchanged database.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "app/pipeline/cook.h"
#include "app/pipeline/kitchen_for_tree.h"
#include "planner/motion/robot_model.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/error.h"
#include "src/store/store.h"
#include "tests/support/commands.h"
#include "tests/support/corpus.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using test::contains;
using test::quoted;
using test::run_foonkb;

namespace {

// A cheese-and-water pot: the cheese is grated (the map sends grating to the human) into a bowl, the
// water poured from its measuring cup into the pot, then the bowl's cheese poured in after it.
constexpr const char* kCheesePot =
    "O1\tcheese\t0\nS1\twhole\nO2\tgrater\t1\nS2\tclean\nO3\tbowl\t0\nS3\tempty\n"
    "M1\tgrate\t0:01\t0:05\n"
    "O1\tcheese\t0\nS4\tgrated\nS5\tin\t[bowl]\nO3\tbowl\t0\nS6\tcontains\t{cheese}\n//\n"
    "O4\tmeasuring cup\t1\nS6\tcontains\t{water}\nO5\twater\t0\nS5\tin\t[measuring cup]\nO6\tpot\t0\nS3\tempty\n"
    "M2\tpour\t0:06\t0:08\n"
    "O6\tpot\t0\nS6\tcontains\t{water}\nO5\twater\t0\nS5\tin\t[pot]\n//\n"
    "O3\tbowl\t1\nS6\tcontains\t{cheese}\nO1\tcheese\t0\nS4\tgrated\nS5\tin\t[bowl]\nO6\tpot\t0\nS6\tcontains\t{water}\n"
    "M2\tpour\t0:09\t0:12\n"
    "O6\tpot\t0\nS6\tcontains\t{cheese, water}\nO1\tcheese\t0\nS4\tgrated\nS5\tin\t[pot]\n//\n";

const std::vector<std::string> kFullPot = {"contains{cheese, water}"};

// Eggs and milk whisked into an egg mixture, which is then poured into the frying pan: the mixture is
// no kitchen object, but it is made of two that are.
constexpr const char* kEggMixture =
    "O1\tbowl\t0\nS1\tcontains\t{egg, milk}\nO2\tegg\t0\nS2\tin\t[bowl]\nO3\tmilk\t0\nS2\tin\t[bowl]\n"
    "O4\twhisk\t1\nS3\tclean\n"
    "M1\tmix\t0:01\t0:05\n"
    "O1\tbowl\t0\nS4\tcontains\t{egg mixture}\nO5\tegg mixture\t0\nS2\tin\t[bowl]\nS5\tmixed\nO4\twhisk\t1\nS6\tdirty\n//\n"
    "O1\tbowl\t1\nS4\tcontains\t{egg mixture}\nO5\tegg mixture\t0\nS2\tin\t[bowl]\nS5\tmixed\nO6\tfrying pan\t0\nS7\tempty\n"
    "M2\tpour\t0:06\t0:08\n"
    "O6\tfrying pan\t0\nS4\tcontains\t{egg mixture}\nO5\tegg mixture\t0\nS8\tin\t[frying pan]\nS5\tmixed\n//\n";

// A database in `folder` with the FOON text files imported by the command line, as a user does it.
std::filesystem::path imported(const std::filesystem::path& folder, const std::vector<std::filesystem::path>& files) {
  const std::filesystem::path database = folder / "kb.db";
  std::string arguments = "import";
  for (const auto& file : files) arguments += " " + quoted(file.string());
  const test::CommandResult result = run_foonkb(folder, arguments, database.string());
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  return database;
}

std::filesystem::path kitchen_for(const std::filesystem::path& database, const std::string& goal,
                                  const std::vector<std::string>& states, const std::filesystem::path& out) {
  pipeline::KitchenRequest request;
  request.dish.goal = goal;
  request.dish.states = states;
  request.out = out;
  pipeline::ProgressLog progress;
  pipeline::generate_kitchen(request, database, progress);
  return out;
}

pipeline::CookReport cook(const std::filesystem::path& database, const std::string& goal,
                          const std::vector<std::string>& states, const std::filesystem::path& kitchen,
                          const std::filesystem::path& out) {
  pipeline::CookRequest request;
  request.dish.goal = goal;
  request.dish.states = states;
  request.environment = kitchen;
  request.out = out;
  pipeline::ProgressLog progress;
  return pipeline::cook(request, database, progress);
}

std::vector<std::string> motions_of(const pipeline::CookStep& step) {
  std::vector<std::string> motions;
  for (const task::PlanStep& action : step.actions) motions.push_back(action.motion);
  return motions;
}

bool inside(const task::Region& region, const task::Vector3& position) {
  for (size_t axis = 0; axis < 2; ++axis)
    if (std::abs(position[axis] - (*region.center)[axis]) > (*region.size)[axis] / 2 + 1e-9) return false;
  return true;
}

}  // namespace

TEST_CASE("cook: the corpus peanut butter and jelly sandwich, its 4 units as read from the file") {
  const auto folder = test::scratch_folder("pipeline_cook/sandwich");
  const auto recipe = test::corpus_folder() / "0024-peanut_butter_and_jelly.txt";
  const auto database = imported(folder, {recipe});

  // The kitchen: the tree's leaves (bread, plate, the jar with the peanut butter and the jelly, the
  // knife), each a thing of its class in the storage region of its kind, inside the region's box.
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const task::Environment kitchen = task::Environment::load(kitchen_for(database, "sandwich", {}, folder / "kitchen.json"), library);
  for (const char* name : {"bread", "plate", "jar", "peanut butter", "jelly", "knife"}) REQUIRE(kitchen.find_object(name));
  CHECK(kitchen.find_object("bread")->place == "Left storage");
  CHECK(kitchen.find_object("plate")->place == "Right storage");
  CHECK(kitchen.find_object("plate")->kind == task::EntityKind::Container);
  CHECK(kitchen.find_object("knife")->kind == task::EntityKind::Tool);
  CHECK(kitchen.find_object("knife")->use == "cut");
  CHECK(kitchen.find_object("peanut butter")->place == "jar");
  CHECK(kitchen.find_object("peanut butter")->form == task::PhysicalForm::Paste);
  for (const task::EnvironmentObject& object : kitchen.objects)
    if (const task::Region* region = kitchen.find_region(object.place)) {
      INFO(object.name);
      REQUIRE(object.position);
      CHECK(inside(*region, *object.position));
    }

  const pipeline::CookReport report = cook(database, "sandwich", {}, folder / "kitchen.json", folder / "script.json");
  REQUIRE(report.steps.size() == 4);
  // 1 (line 1): bread and an empty plate, pick-and-place -> the bread on the plate: the robot. The
  // plate stands where only the right hand reaches, the bread where only the left does: one of them
  // goes to the Workspace first, so Pick, Pick, Place, Place (4 actions), the last putting the bread
  // on the plate.
  const pipeline::CookStep& place = report.steps[0];
  CHECK(place.motion == "pick-and-place");
  CHECK(place.origin == "0024-peanut_butter_and_jelly line 1");
  REQUIRE(place.by_robot);
  CHECK(place.robot_motions == std::vector<std::string>{"Place"});
  const std::vector<std::string> motions = motions_of(place);
  CHECK(motions.size() == 4);
  CHECK(std::count(motions.begin(), motions.end(), "Pick") == 2);
  CHECK(std::count(motions.begin(), motions.end(), "Place") == 2);
  REQUIRE_FALSE(place.actions.empty());
  CHECK(*place.actions.back().argument("object") == "bread");
  CHECK(*place.actions.back().argument("location") == "plate");
  // The robot's actions hold from the kitchen's start.
  const task::World world(library, kitchen);
  CHECK(task::Validator(world).validate(task::Plan{"sandwich", place.actions}).ok());

  // 2 (line 12), 3 (line 27): spread the peanut butter, then the jelly, with the knife: the bread
  // "contains" them, so each is to lie on the bread, which Spread does with a tool of use "spread";
  // the kitchen's knife is a cutting knife, so no plan reaches it: a human step naming the target.
  for (size_t i : {1, 2}) {
    const pipeline::CookStep& spread = report.steps[i];
    CHECK(spread.motion == "spread");
    CHECK_FALSE(spread.by_robot);
    CHECK(spread.actions.empty());
    CHECK(contains(spread.reason, "the task planner found no robot plan"));
    CHECK(contains(spread.reason, std::string(i == 1 ? "peanut butter" : "jelly") + " place bread wanted"));
  }
  CHECK(report.steps[1].origin == "0024-peanut_butter_and_jelly line 12");
  CHECK(contains(report.steps[1].text, "jar contains{peanut butter}"));
  CHECK(contains(report.steps[1].text, "knife clean (in motion)"));
  CHECK(report.steps[2].origin == "0024-peanut_butter_and_jelly line 27");
  CHECK(contains(report.steps[2].text, "jelly in[jar]"));
  // 4 (line 43): the bread becomes the sandwich, a product made of the bread: on the plate with the
  // peanut butter and the jelly on it, as the human's spreading left it. The robot's, with no action.
  CHECK(report.steps[3].motion == "pick-and-place");
  CHECK(report.steps[3].by_robot);
  CHECK(report.steps[3].actions.empty());
  CHECK(report.robot_units == 2);
  CHECK(report.human_units == 2);
  CHECK(report.actions == 4);

  // The script, both forms, and the merge: one source of kind plan, once.
  std::ifstream json(report.files.json);
  const nlohmann::json script = nlohmann::json::parse(json);
  REQUIRE(script["steps"].size() == 4);
  CHECK(script["steps"][0]["by"] == "robot");
  CHECK(script["steps"][0]["actions"].size() == 4);
  CHECK(script["steps"][1]["by"] == "human");
  CHECK(contains(script["steps"][1]["foon"].get<std::string>(), "spread"));
  std::ifstream text_file(report.files.text);
  const std::string text((std::istreambuf_iterator<char>(text_file)), std::istreambuf_iterator<char>());
  CHECK(contains(text, "Place | bread | Left hand | plate"));
  // Motion-planned as cook plans it: every action has a motion.
  CHECK(report.motion_planned);
  CHECK(report.moved_actions == report.actions);
  CHECK(contains(text, "human: "));
  REQUIRE(report.merged);
  CHECK_FALSE(report.merged->source_was_known);
  CHECK(report.merged->units_seen == 4 + 2);  // 4 robot actions, 2 human units
  const auto plans = Store::open(database).recipes();
  CHECK(std::count_if(plans.begin(), plans.end(), [](const RecipeSummary& stored) { return stored.kind == "plan"; }) == 1);
  const pipeline::CookReport again = cook(database, "sandwich", {}, folder / "kitchen.json", folder / "script.json");
  REQUIRE(again.merged);
  CHECK(again.merged->source_was_known);
}

TEST_CASE("cook: a motion the map sends to the human is a human step whose effect the robot's next plan starts from, and a liquid is poured") {
  const auto folder = test::scratch_folder("pipeline_cook/cheese_pot");
  const auto database = imported(folder, {test::write_scratch_file("pipeline_cook/cheese_pot/cheese_pot.txt", kCheesePot)});
  const auto kitchen_file = kitchen_for(database, "pot", kFullPot, folder / "kitchen.json");
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const task::Environment kitchen = task::Environment::load(kitchen_file, library);
  REQUIRE(kitchen.find_object("water"));
  CHECK(kitchen.find_object("water")->form == task::PhysicalForm::Liquid);
  CHECK(kitchen.find_object("water")->place == "measuring cup");
  CHECK(kitchen.find_object("bowl")->place == "Right storage");  // empty at the start

  const pipeline::CookReport report = cook(database, "pot", kFullPot, kitchen_file, folder / "script.json");
  REQUIRE(report.steps.size() == 3);
  // Grating: the map's reason, the FOON unit kept.
  CHECK(report.steps[0].motion == "grate");
  CHECK_FALSE(report.steps[0].by_robot);
  CHECK(contains(report.steps[0].reason, "grater"));
  CHECK(contains(report.steps[0].text, "cheese grated in[bowl]"));
  // The water is a liquid: it moves with its measuring cup, poured, never grasped.
  REQUIRE(report.steps[1].by_robot);
  const std::vector<std::string> water = motions_of(report.steps[1]);
  CHECK(std::count(water.begin(), water.end(), "Pour") == 1);
  for (const task::PlanStep& action : report.steps[1].actions) CHECK(*action.argument("object") != "water");
  // The bowl holds the cheese only because the human's grating put it there: the robot pours it.
  REQUIRE(report.steps[2].by_robot);
  REQUIRE_FALSE(report.steps[2].actions.empty());
  const task::PlanStep& pour = report.steps[2].actions.back();
  CHECK(pour.motion == "Pour");
  CHECK(*pour.argument("object") == "bowl");
  CHECK(*pour.argument("to") == "pot");
  // A grasp of the water is refused by the validator, naming the form.
  const task::World world(library, kitchen);
  const auto grasp = task::Validator(world).validate(
      task::Plan{"water", {task::PlanStep{"Pick", {{"object", "water"}, {"hand", "Left hand"}, {"location", "measuring cup"}}}}});
  REQUIRE_FALSE(grasp.ok());
  CHECK(contains(grasp.failure->message + task::feedback_text(*grasp.failure), "liquid"));
}

TEST_CASE("cook: a product of an earlier unit stands for the ingredients it was made of") {
  const auto folder = test::scratch_folder("pipeline_cook/egg_mixture");
  const auto database = imported(folder, {test::write_scratch_file("pipeline_cook/egg_mixture/egg_mixture.txt", kEggMixture)});
  const auto kitchen_file = kitchen_for(database, "frying pan", {"contains{egg mixture}"}, folder / "kitchen.json");
  const pipeline::CookReport report = cook(database, "frying pan", {"contains{egg mixture}"}, kitchen_file, folder / "script.json");
  REQUIRE(report.steps.size() == 2);
  // 1: whisking makes the egg mixture, made of the egg and the milk: both are mixed, by the whisk in
  // the bowl (a mixing vessel) where they lie.
  REQUIRE(report.steps[0].by_robot);
  const std::vector<std::string> mix = motions_of(report.steps[0]);
  CHECK(std::count(mix.begin(), mix.end(), "Mix") == 1);
  CHECK(*report.steps[0].actions.back().argument("object") == "bowl");
  // 2: the mixture goes into the frying pan, so the egg and the milk do: the bowl is poured.
  REQUIRE(report.steps[1].by_robot);
  REQUIRE_FALSE(report.steps[1].actions.empty());
  const task::PlanStep& pour = report.steps[1].actions.back();
  CHECK(pour.motion == "Pour");
  CHECK(*pour.argument("object") == "bowl");
  CHECK(*pour.argument("to") == "frying pan");
  CHECK(report.human_units == 0);
  for (const std::string& note : report.notes) CHECK_FALSE(contains(note, "egg mixture is no object of the kitchen"));
  // The robot's whole part holds from the kitchen's start, and leaves both ingredients in the pan, mixed.
  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const task::Environment kitchen = task::Environment::load(kitchen_file, library);
  const task::World world(library, kitchen);
  task::Plan plan{"egg mixture", report.steps[0].actions};
  plan.steps.insert(plan.steps.end(), report.steps[1].actions.begin(), report.steps[1].actions.end());
  const task::ValidationResult check = task::Validator(world).validate(plan);
  REQUIRE(check.ok());
  for (const char* name : {"egg", "milk"}) {
    INFO(name);
    CHECK(world.name(world.place(check.final_state, *world.find(name))) == "frying pan");
  }
}

TEST_CASE("cook: an unknown goal, a kitchen missing a tree input and a motion the map cannot ground fail with their exit codes and change nothing") {
  const auto folder = test::scratch_folder("pipeline_cook/bad_inputs");
  const auto levitate = test::write_scratch_file(
      "pipeline_cook/bad_inputs/levitate.txt",
      "O1\tcheese\t0\nS1\twhole\nM1\tlevitate\t0:01\t0:02\nO1\tcheese\t0\nS2\ton\t[plate]\n//\n");
  const auto database = imported(folder, {test::write_scratch_file("pipeline_cook/bad_inputs/cheese_pot.txt", kCheesePot), levitate});
  const auto kitchen_file = kitchen_for(database, "pot", kFullPot, folder / "kitchen.json");
  const std::string before = test::database_dump(database);
  const std::string db = database.string();

  const auto unknown = run_foonkb(folder, "cook --goal 'cheese pott' --state 'contains{cheese}' --env " + quoted(kitchen_file.string()) + " --out a.json", db);
  CHECK(unknown.exit_code == 3);
  CHECK(contains(unknown.output, "no object node that satisfies the goal \"cheese pott contains{cheese}\""));
  CHECK(contains(unknown.output, "closest labels: cheese, pot"));

  const auto lacking = run_foonkb(folder, "cook --goal pot --state 'contains{cheese, water}' --env " + quoted(test::environment_file().string()) + " --out b.json", db);
  CHECK(lacking.exit_code == 3);
  CHECK(contains(lacking.output, "the kitchen lacks"));
  CHECK(contains(lacking.output, "measuring cup contains{water}"));

  const auto ungrounded = run_foonkb(folder, "cook --goal cheese --state 'on[plate]' --env " + quoted(kitchen_file.string()) +
                                                 " --out c.json", db);
  CHECK(ungrounded.exit_code == 2);
  CHECK(contains(ungrounded.output, "no decision for the motion \"levitate\""));
  CHECK(contains(ungrounded.output, levitate.string() + ":1:"));

  // The robot cook moves the plan with: an arm whose carry point is two numbers, at its file and path.
  nlohmann::json robot = test::read_json(motion::default_robot_model_path());
  robot["arms"][1]["carry_point"] = nlohmann::json::array({0.35, 0.42});
  const auto robot_file = test::write_scratch_file("pipeline_cook/bad_inputs/robot.json", robot.dump(1));
  const auto bad_robot = run_foonkb(folder, "cook --goal pot --state 'contains{cheese, water}' --env " + quoted(kitchen_file.string()) +
                                                " --out d.json --robot " + quoted(robot_file.string()), db);
  CHECK(bad_robot.exit_code == 2);
  CHECK(contains(bad_robot.output, robot_file.string()));
  CHECK(contains(bad_robot.output, "/arms/1/carry_point"));

  const auto negative_rounds = run_foonkb(folder, "cook --goal pot --state 'contains{cheese, water}' --env " + quoted(kitchen_file.string()) +
                                                      " --out e.json --motion-rounds -1", db);
  CHECK(negative_rounds.exit_code == 1);
  CHECK(contains(negative_rounds.output, "--motion-rounds"));

  CHECK(test::database_dump(database) == before);
  for (const char* written : {"a.json", "b.json", "c.json", "c.txt", "d.json", "d.txt", "e.json"})
    CHECK_FALSE(std::filesystem::exists(folder / written));
}

TEST_CASE("kitchen: what finds no free spot within reach stands on a counter behind the table that no hand reaches") {
  // One unit with eight machines besides the bread: the Workspace, which holds the stove and the
  // cutting board, has no room within reach for another, the storage regions for a few; the rest
  // must go somewhere the planners know of.
  const auto folder = test::scratch_folder("kitchen_counter");
  std::string unit = "O1\tbread\t0\nS1\twhole\n";
  const std::vector<std::string> machines = {"oven", "microwave", "grill", "toaster", "refrigerator", "blender", "rice cooker", "kettle"};
  for (size_t i = 0; i < machines.size(); ++i) unit += "O" + std::to_string(i + 2) + "\t" + machines[i] + "\t1\nS2\tclean\n";
  unit += "M1\ttoast\t0:01\t0:05\nO1\tbread\t0\nS3\ttoasted\n//\n";
  test::write_file(folder / "machines.txt", unit);
  const std::filesystem::path database = imported(folder, {folder / "machines.txt"});
  const std::filesystem::path file = kitchen_for(database, "bread", {"toasted"}, folder / "kitchen.json");
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const task::Environment kitchen = task::Environment::load(file, library);

  const task::Region* counter = kitchen.find_region("Back counter");
  REQUIRE(counter);
  double far_edge = 0;
  for (const task::Region& region : kitchen.regions)
    if (&region != counter) far_edge = std::max(far_edge, (*region.center)[1] + (*region.size)[1] / 2);
  CHECK((*counter->center)[1] - (*counter->size)[1] / 2 > far_edge);
  for (const task::Hand& hand : kitchen.hands) {
    REQUIRE(hand.reaches);
    CHECK(std::find(hand.reaches->begin(), hand.reaches->end(), "Back counter") == hand.reaches->end());
  }
  size_t on_counter = 0, reached = 0;
  for (const std::string& machine : machines) {
    const task::EnvironmentObject* object = kitchen.find_object(machine);
    REQUIRE(object);
    INFO(machine << " on " << object->place);
    REQUIRE(object->position);  // every machine has a spot: on the Workspace or on the counter
    const task::Region* region = kitchen.find_region(object->place);
    REQUIRE(region);
    CHECK(inside(*region, *object->position));
    on_counter += region == counter ? 1 : 0;
    reached += region != counter ? 1 : 0;
  }
  CHECK(on_counter > 0);
  CHECK(reached > 0);
}

TEST_CASE("kitchen: each region keeps its free share, and a thing at one end of the Workspace is reached by the near arm only") {
  // Fourteen solid ingredients for one bowl: the Left storage takes what leaves 30 % of it free, the
  // rest spills onto the Workspace. Written by hand from the robot file (bases at x = -0.3 and 0.3,
  // y = 0.12; a UR3e's arm is 0.5 m long): a thing on the Workspace more than 0.55 m from one base is
  // reached by the other hand alone, and says so; one within 0.35 m of both bases by both, and says
  // nothing.
  const auto folder = test::scratch_folder("kitchen_reach");
  const std::vector<std::string> ingredients = {"apple", "banana", "carrot", "potato", "onion", "tomato", "cucumber",
                                                "lemon", "orange", "pear", "zucchini", "avocado", "peach", "mango"};
  std::string unit = "O1\tbowl\t1\nS1\tempty\n";
  for (size_t i = 0; i < ingredients.size(); ++i) unit += "O" + std::to_string(i + 2) + "\t" + ingredients[i] + "\t1\nS2\twhole\n";
  unit += "M1\tmix\t0:01\t0:05\nO1\tfruit mix\t0\nS3\tin\t[bowl]\n//\n";
  test::write_file(folder / "fruit.txt", unit);
  const std::filesystem::path database = imported(folder, {folder / "fruit.txt"});
  const std::filesystem::path file = kitchen_for(database, "fruit mix", {"in[bowl]"}, folder / "kitchen.json");
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const task::Environment kitchen = task::Environment::load(file, library);

  const pipeline::KitchenSettings settings;
  size_t on_workspace = 0, one_hand = 0;
  for (const task::Region& region : kitchen.regions) {
    double taken = 0;
    for (const task::EnvironmentObject& object : kitchen.objects) {
      if (object.place != region.name) continue;
      const auto [width, depth] = task::footprint(object.geometry);
      taken += (width + 0.04) * (depth + 0.04);
    }
    INFO(region.name << ": " << taken << " m2 taken");
    if (region.name != "Back counter")
      CHECK(taken <= (1 - settings.free_share) * (*region.size)[0] * (*region.size)[1] + 1e-9);
  }
  for (const task::EnvironmentObject& object : kitchen.objects) {
    if (object.place != "Workspace" || !object.position) continue;
    ++on_workspace;
    const double from_left = std::hypot((*object.position)[0] + 0.3, (*object.position)[1] - 0.12);
    const double from_right = std::hypot((*object.position)[0] - 0.3, (*object.position)[1] - 0.12);
    INFO(object.name << " at " << (*object.position)[0] << ", " << (*object.position)[1]);
    if (from_right > 0.55) {
      REQUIRE(object.reached_by);
      CHECK(*object.reached_by == std::vector<std::string>{"Left hand"});
      ++one_hand;
    } else if (from_left > 0.55) {
      REQUIRE(object.reached_by);
      CHECK(*object.reached_by == std::vector<std::string>{"Right hand"});
      ++one_hand;
    } else if (from_left < 0.35 && from_right < 0.35) {
      CHECK_FALSE(object.reached_by);
    }
  }
  CHECK(on_workspace > 2);  // the stove, the cutting board and some of the spill
  CHECK(one_hand > 0);
}

TEST_CASE("kitchen: a storage region keeps a spot free for the largest thing at home there, even one that starts on the stove") {
  // A frying pan on the stove and four utensils for one unit. Written by hand: utensils and
  // containers are at home in the Right storage (0.4 m by 0.6 m), where the pan (0.2 m across) would
  // be put down off the stove; laid out first-free with 4 cm between footprints, the knife, the plate,
  // the bowl and the fork leave no 0.28 m square of it free, so one of them goes elsewhere.
  const auto folder = test::scratch_folder("kitchen_room");
  test::write_file(folder / "pan.txt",
                   "O1\tfrying pan\t0\nS1\ton\t[stove]\nO2\tknife\t1\nS2\tclean\nO3\tplate\t0\nS3\tempty\n"
                   "O4\tbowl\t0\nS3\tempty\nO5\tfork\t1\nS2\tclean\n"
                   "M1\tmix\t0:01\t0:05\nO6\tpan mix\t0\nS4\tin\t[frying pan]\n//\n");
  const std::filesystem::path database = imported(folder, {folder / "pan.txt"});
  const std::filesystem::path file = kitchen_for(database, "pan mix", {"in[frying pan]"}, folder / "kitchen.json");
  const task::MotionLibrary library = task::MotionLibrary::load(test::motion_library_file());
  const task::Environment kitchen = task::Environment::load(file, library);

  const task::EnvironmentObject* pan = kitchen.find_object("frying pan");
  REQUIRE(pan);
  CHECK(pan->place == "stove");
  const task::Region& storage = *kitchen.find_region("Right storage");
  const auto [pan_width, pan_depth] = task::footprint(pan->geometry);
  std::vector<std::pair<task::Vector3, task::Geometry>> standing;
  for (const task::EnvironmentObject& object : kitchen.objects)
    if (object.place == storage.name && object.position) standing.push_back({*object.position, object.geometry});
  CHECK(standing.size() >= 3);
  const auto free_at = [&](double x, double y) {
    for (const auto& [position, geometry] : standing) {
      const auto [width, depth] = task::footprint(geometry);
      if (std::abs(position[0] - x) < (width + pan_width) / 2 + 0.04 - 1e-9 &&
          std::abs(position[1] - y) < (depth + pan_depth) / 2 + 0.04 - 1e-9)
        return false;
    }
    return true;
  };
  bool room = false;
  const task::Vector3& center = *storage.center;
  const task::Vector3& size = *storage.size;
  for (double y = center[1] - (size[1] - pan_depth) / 2; y <= center[1] + (size[1] - pan_depth) / 2 + 1e-9 && !room; y += 0.01)
    for (double x = center[0] - (size[0] - pan_width) / 2; x <= center[0] + (size[0] - pan_width) / 2 + 1e-9 && !room; x += 0.01)
      room = free_at(x, y);
  CHECK(room);
}
