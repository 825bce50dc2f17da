#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/task/offline_planner.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"

using namespace foonkb;
using namespace foonkb::task;

namespace {

const std::vector<std::string> kRecipes = {"gyudon", "beef_stir_fry", "onion_salad", "scrambled_egg", "tomato_salad"};
// The default planner's plan length for each sample recipe (README, "Task planning").
const std::map<std::string, size_t> kPlanSteps = {
    {"gyudon", 27}, {"beef_stir_fry", 9}, {"onion_salad", 17}, {"scrambled_egg", 15}, {"tomato_salad", 9}};

using Kitchen = test::SampleKitchen;

PlannerSettings mode(PlannerSettings::Mode mode) {
  PlannerSettings settings;
  settings.mode = mode;
  return settings;
}

// The heuristic's bound at the start: a joint search allowed no expansion still takes the start
// from the open list, so its fewest_possible is the start's f, which is its heuristic value.
size_t start_bound(const World& world, const Targets& targets) {
  PlannerSettings settings = mode(PlannerSettings::Mode::Joint);
  settings.max_expansions = 0;
  return OfflinePlanner(world, targets, settings).plan().fewest_possible;
}

bool has_step(const Plan& plan, const std::string& text, const MotionLibrary& library) {
  for (const PlanStep& step : plan.steps)
    if (plan_to_text(Plan{"", {step}}, library).find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("every sample recipe is planned, re-checked by the validator, and each scene holds at its end") {
  Kitchen k;
  for (const std::string& name : kRecipes) {
    INFO(name);
    const Targets targets = k.recipe(name);
    const OfflinePlanner planner(k.world, targets);
    const PlanResult result = planner.plan();
    REQUIRE(result.solved());
    CHECK_FALSE(result.plan.steps.empty());
    const ValidationResult check = k.validator.validate(result.plan);
    REQUIRE(check.ok());
    CHECK(check.steps_checked == result.plan.steps.size());
    // Replay step by step: when the steps of a scene are done, that scene's targets hold.
    WorldState state = k.world.initial_state();
    for (size_t s = 0; s < result.plan.steps.size(); ++s) {
      REQUIRE_FALSE(k.validator.step(state, result.actions[s], s).has_value());
      const int scene = result.plan.steps[s].scene;
      const bool last_of_scene = s + 1 == result.plan.steps.size() || result.plan.steps[s + 1].scene != scene;
      if (last_of_scene) CHECK(planner.satisfied(state, static_cast<size_t>(scene - 1)));
    }
    for (size_t scene = 0; scene < targets.scenes.size(); ++scene)
      if (targets.scenes[scene].targets.empty()) CHECK(planner.satisfied(state, scene));
    CHECK(planner.satisfied(state, targets.scenes.size() - 1));
  }
}

TEST_CASE("gyudon: the plan adds the onion cutting the video never shows") {
  Kitchen k;
  const Targets targets = k.recipe("gyudon");
  const PlanResult result = OfflinePlanner(k.world, targets).plan();
  REQUIRE(result.solved());
  CHECK(has_step(result.plan, "Pick | knife |", k.library));
  CHECK(has_step(result.plan, "Cut | onion |", k.library));
  // The onion is cut before it goes into the pan (scene 4), not later.
  for (const PlanStep& step : result.plan.steps)
    if (step.motion == "Cut") CHECK(step.scene == 4);
}

TEST_CASE("six motions, gyudon: a 29-step plan exists, so no bound may prove the planner's longer plan shortest") {
  // The seasoning is mixed first, while the hands are free, so the spatula stays in the right hand
  // from the first Cook to the second: 29 steps, where lookahead's scene by scene plan takes 31.
  Kitchen k(test::kPaperMotions);
  const Targets targets = k.recipe("gyudon");
  const Plan plan = parse_plan_text(
      "Pick | bowl | Right hand | Right storage\n"
      "Place | bowl | Right hand | Workspace\n"
      "Pick | sauce cup | Left hand | Left storage\n"
      "Pour | sauce cup | Left hand | bowl\n"
      "Place | sauce cup | Left hand | Workspace\n"
      "Pick | chopsticks | Right hand | Right storage\n"
      "Mix | bowl | Right hand | chopsticks\n"
      "Place | chopsticks | Right hand | Right storage\n"
      "Pick | frying pan | Right hand | Right storage\n"
      "Place | frying pan | Right hand | stove\n"
      "Pick | meat tray | Left hand | Left storage\n"
      "Pour | meat tray | Left hand | frying pan\n"
      "Place | meat tray | Left hand | Left storage\n"
      "Pick | onion | Left hand | Left storage\n"
      "Place | onion | Left hand | cutting board\n"
      "Pick | knife | Right hand | Right storage\n"
      "Cut | onion | Right hand | knife | cutting board\n"
      "Place | knife | Right hand | Right storage\n"
      "Pick | cutting board | Left hand | Workspace\n"
      "Pour | cutting board | Left hand | frying pan\n"
      "Place | cutting board | Left hand | Workspace\n"
      "Pick | spatula | Right hand | Right storage\n"
      "Cook | frying pan | Right hand | spatula | stove\n"
      "Pick | bowl | Left hand | Workspace\n"
      "Pour | bowl | Left hand | frying pan\n"
      "Cook | frying pan | Right hand | spatula | stove\n"
      "Place | bowl | Left hand | Workspace\n"
      "Pick | frying pan | Left hand | stove\n"
      "Pour | frying pan | Left hand | rice bowl\n",
      "gyudon_29", k.library);
  REQUIRE(plan.steps.size() == 29);
  const OfflinePlanner planner(k.world, targets);
  WorldState state = k.world.initial_state();
  size_t scene = 0;
  auto advance = [&] {
    while (scene < targets.scenes.size() && planner.satisfied(state, scene)) ++scene;
  };
  advance();
  for (size_t s = 0; s < plan.steps.size(); ++s) {
    const auto resolved = k.validator.resolve(plan.steps[s], s);
    REQUIRE(std::holds_alternative<Action>(resolved));
    REQUIRE_FALSE(k.validator.step(state, std::get<Action>(resolved), s));
    advance();
  }
  CHECK(scene == targets.scenes.size());  // every scene's targets held in order
  const PlanResult result = planner.plan();
  REQUIRE(result.solved());
  CHECK(result.fewest_possible <= plan.steps.size());
  CHECK(start_bound(k.world, targets) <= plan.steps.size());
  // Without the states for the rests the planner keeps lookahead's longer plan; its proof must not
  // call that plan shortest.
  PlannerSettings no_suffixes;
  no_suffixes.suffix_expansions = 0;
  const PlanResult longer = OfflinePlanner(k.world, targets, no_suffixes).plan();
  REQUIRE(longer.solved());
  REQUIRE(longer.plan.steps.size() > plan.steps.size());
  CHECK_FALSE((longer.status == PlanStatus::ProvenShortest));
  CHECK(longer.fewest_possible <= plan.steps.size());
}

TEST_CASE("six motions, gyudon: the default planner shortens lookahead's 31 steps to 29 from the spatula's first pick") {
  Kitchen k(test::kPaperMotions);
  const Targets targets = k.recipe("gyudon");
  const PlanResult lookahead = OfflinePlanner(k.world, targets, mode(PlannerSettings::Mode::Lookahead)).plan();
  REQUIRE(lookahead.solved());
  REQUIRE(lookahead.plan.steps.size() == 31);
  // Lookahead puts the spatula back between the Cooks, unused, to mix the seasoning.
  CHECK(has_step(lookahead.plan, "Place | spatula |", k.library));

  const OfflinePlanner planner(k.world, targets);
  const PlanResult shortest = planner.plan();
  REQUIRE(shortest.solved());
  REQUIRE(shortest.plan.steps.size() == 29);
  const ValidationResult check = k.validator.validate(shortest.plan);
  REQUIRE(check.ok());
  CHECK(check.steps_checked == 29);
  CHECK(planner.satisfied(check.final_state, targets.scenes.size() - 1));
  CHECK_FALSE(has_step(shortest.plan, "Place | spatula |", k.library));
  // The steps before the spatula's first pick are lookahead's.
  for (size_t s = 0; s < 12; ++s) CHECK(shortest.actions[s] == lookahead.actions[s]);
  CHECK_FALSE((shortest.status == PlanStatus::ProvenShortest));
  CHECK(shortest.fewest_possible > 0);
  CHECK(shortest.fewest_possible < 29);

  Kitchen again(test::kPaperMotions);
  CHECK(plan_to_json(OfflinePlanner(again.world, again.recipe("gyudon")).plan().plan, again.library) ==
        plan_to_json(shortest.plan, k.library));

  // With no states for the rests, the 31 steps stay: neither the proof, in its 1,000 states, nor the
  // weighted searches after it find a shorter plan.
  PlannerSettings no_suffixes;
  no_suffixes.suffix_expansions = 0;
  const PlanResult unshortened = OfflinePlanner(k.world, targets, no_suffixes).plan();
  REQUIRE(unshortened.solved());
  CHECK(unshortened.plan.steps.size() == 31);
}

TEST_CASE("the greedy trap: greedy parks the onion in the sauce cup and fails, lookahead solves it") {
  Kitchen k;
  const Targets targets = k.recipe("onion_salad");
  const PlanResult greedy = OfflinePlanner(k.world, targets, mode(PlannerSettings::Mode::Greedy)).plan();
  CHECK_FALSE(greedy.solved());
  CHECK(greedy.failed_scene == 3);
  CHECK(greedy.reason.find("onion") != std::string::npos);
  CHECK(greedy.reason.find("mixed") != std::string::npos);
  CHECK(has_step(greedy.plan, "Pour | cutting board | Left hand | sauce cup", k.library));

  const PlanResult lookahead = OfflinePlanner(k.world, targets).plan();
  REQUIRE(lookahead.solved());
  REQUIRE(k.validator.validate(lookahead.plan).ok());
  CHECK_FALSE(has_step(lookahead.plan, "Pour | cutting board | Left hand | sauce cup", k.library));
  const WorldState end = k.validator.validate(lookahead.plan).final_state;
  const EntityId onion = *k.world.find("onion");
  CHECK(k.world.value_name(0, k.world.value(end, onion, 0)) == "cut");
  CHECK(k.world.name(k.world.place(end, onion)) == "plate");
}

TEST_CASE("six motions: joint search agrees with lookahead on beef stir fry and scrambled egg, and beats it on tomato salad") {
  Kitchen k(test::kPaperMotions);
  for (const std::string name : {"beef_stir_fry", "scrambled_egg", "tomato_salad"}) {
    INFO(name);
    const Targets targets = k.recipe(name);
    const PlanResult joint = OfflinePlanner(k.world, targets, mode(PlannerSettings::Mode::Joint)).plan();
    const PlanResult lookahead = OfflinePlanner(k.world, targets, mode(PlannerSettings::Mode::Lookahead)).plan();
    REQUIRE(joint.solved());
    REQUIRE(lookahead.solved());
    CHECK((joint.status == PlanStatus::ProvenShortest));
    CHECK_FALSE((lookahead.status == PlanStatus::ProvenShortest));
    CHECK(k.validator.validate(joint.plan).ok());
    if (name == "tomato_salad") {
      // Scene by scene, the tomato goes onto the plate first (fewest steps) and the plate must then
      // come to the Workspace for the left hand's sauce cup: 12 steps. Joint pours the sauce onto
      // the board first and both onto the plate with one pour: 9.
      CHECK(joint.plan.steps.size() == 9);
      CHECK(lookahead.plan.steps.size() == 12);
    } else {
      CHECK(joint.plan.steps.size() == lookahead.plan.steps.size());
    }
  }
}

TEST_CASE("the default planner's plans: valid, as short as joint search's, and proven shortest or saying not") {
  Kitchen k;
  for (const std::string& name : kRecipes) {
    INFO(name);
    const Targets targets = k.recipe(name);
    const PlanResult shortest = OfflinePlanner(k.world, targets).plan();
    REQUIRE(shortest.solved());
    CHECK(k.validator.validate(shortest.plan).ok());
    if ((shortest.status == PlanStatus::ProvenShortest)) {
      CHECK(shortest.fewest_possible == shortest.plan.steps.size());
    } else {
      CHECK(shortest.fewest_possible > 0);
      CHECK(shortest.fewest_possible < shortest.plan.steps.size());
    }
  }
  // Where joint search alone is quick, both give plans of the same length, proven.
  for (const std::string name : {"beef_stir_fry", "scrambled_egg", "tomato_salad"}) {
    INFO(name);
    const Targets targets = k.recipe(name);
    const PlanResult shortest = OfflinePlanner(k.world, targets).plan();
    const PlanResult joint = OfflinePlanner(k.world, targets, mode(PlannerSettings::Mode::Joint)).plan();
    REQUIRE(joint.solved());
    CHECK((joint.status == PlanStatus::ProvenShortest));
    CHECK((shortest.status == PlanStatus::ProvenShortest));
    CHECK(joint.plan.steps.size() == shortest.plan.steps.size());
    if (name == "tomato_salad") CHECK(shortest.plan.steps.size() == 9);
  }
  // With the paper's six motions, the greedy trap's 17 steps of lookahead are proven shortest too.
  const Kitchen paper(test::kPaperMotions);
  const PlanResult onion = OfflinePlanner(paper.world, paper.recipe("onion_salad")).plan();
  REQUIRE(onion.solved());
  CHECK((onion.status == PlanStatus::ProvenShortest));
  CHECK(onion.plan.steps.size() == 17);
}

TEST_CASE("the weighted searches after the proof leave every sample recipe's plan as it is") {
  Kitchen k;
  PlannerSettings no_improvement;
  no_improvement.improve_expansions = 0;
  for (const std::string& name : kRecipes) {
    INFO(name);
    const Targets targets = k.recipe(name);
    const PlanResult plan = OfflinePlanner(k.world, targets).plan();
    const PlanResult unimproved = OfflinePlanner(k.world, targets, no_improvement).plan();
    REQUIRE(plan.solved());
    CHECK(plan.plan.steps.size() == kPlanSteps.at(name));
    CHECK(plan_to_json(plan.plan, k.library) == plan_to_json(unimproved.plan, k.library));
    CHECK((plan.status == unimproved.status));
    CHECK(plan.fewest_possible == unimproved.fewest_possible);
  }
}

TEST_CASE("six motions: a proof search cut short keeps the lookahead plan and says it is not proven shortest") {
  Kitchen k(test::kPaperMotions);
  const Targets targets = k.recipe("onion_salad");
  PlannerSettings settings;
  settings.proof_expansions = 10;  // the proof needs about 800
  settings.improve_expansions = 0;  // and no weighted search after it
  const PlanResult result = OfflinePlanner(k.world, targets, settings).plan();
  REQUIRE(result.solved());
  CHECK_FALSE((result.status == PlanStatus::ProvenShortest));
  CHECK(result.fewest_possible > 0);
  CHECK(result.fewest_possible < result.plan.steps.size());
  CHECK(result.plan.steps.size() == 17);
  CHECK(k.validator.validate(result.plan).ok());
  // Weighted searches after the proof that run out of states below 17 steps prove the plan.
  settings.improve_expansions = 2'000;
  const PlanResult proven = OfflinePlanner(k.world, targets, settings).plan();
  CHECK((proven.status == PlanStatus::ProvenShortest));
  CHECK(proven.fewest_possible == 17);
  CHECK(plan_to_json(proven.plan, k.library) == plan_to_json(result.plan, k.library));
}

TEST_CASE("an unreachable target is reported with its scene and the reason") {
  Kitchen k;
  Targets targets = k.recipe("tomato_salad");
  // Cooked rice can never be cut: Cut wants an ingredient in one piece and nothing uncooks rice.
  targets.scenes[1].targets.push_back(TargetState{"rice", {{"status", "cut"}}, std::nullopt});
  const PlanResult result = OfflinePlanner(k.world, targets).plan();
  CHECK_FALSE(result.solved());
  CHECK_FALSE((result.status == PlanStatus::LimitReached));
  CHECK(result.failed_scene == 2);
  CHECK(result.reason.find("rice status cut") != std::string::npos);
  CHECK(result.reason.find("unreachable") != std::string::npos);
  CHECK(result.reason.find("status cooked") != std::string::npos);
}

TEST_CASE("a target naming a thing the kitchen lacks is bad input with the JSON path") {
  Kitchen k;
  Targets targets = k.recipe("tomato_salad");
  targets.scenes[2].targets.push_back(TargetState{"saffron", {{"place", "plate"}}, std::nullopt});
  try {
    OfflinePlanner planner(k.world, targets);
    FAIL("no error");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(std::string(error.what()).find("/scenes/2/targets/1/object") != std::string::npos);
    CHECK(std::string(error.what()).find("saffron") != std::string::npos);
  }
}

TEST_CASE("same input gives a byte-identical plan") {
  Kitchen k;
  for (const std::string& name : kRecipes) {
    INFO(name);
    const Targets targets = k.recipe(name);
    const PlanResult result = OfflinePlanner(k.world, targets).plan();
    REQUIRE(result.solved());
    REQUIRE(result.plan.steps.size() == kPlanSteps.at(name));
    const std::string first = plan_to_json(result.plan, k.library);
    Kitchen again;
    const std::string second = plan_to_json(OfflinePlanner(again.world, again.recipe(name)).plan().plan, again.library);
    CHECK(first == second);
  }
}

TEST_CASE("re-planning from a mid-recipe state finishes the remaining scenes") {
  Kitchen k;
  const Targets targets = k.recipe("gyudon");
  const OfflinePlanner planner(k.world, targets);
  const PlanResult whole = planner.plan();
  REQUIRE(whole.solved());
  WorldState state = k.world.initial_state();
  size_t s = 0;
  for (; s < whole.actions.size() && whole.plan.steps[s].scene <= 4; ++s)
    REQUIRE_FALSE(k.validator.step(state, whole.actions[s], s).has_value());
  REQUIRE(s > 0);
  REQUIRE(s < whole.actions.size());  // steps of scenes 5 on remain
  const PlanResult rest = planner.plan(state, 4);
  REQUIRE(rest.solved());
  REQUIRE_FALSE(rest.plan.steps.empty());
  CHECK(rest.plan.steps.front().scene == 5);
  CHECK(k.validator.validate(rest.plan, state).ok());
  CHECK(planner.satisfied(k.validator.validate(rest.plan, state).final_state, targets.scenes.size() - 2));
}

TEST_CASE("a search cut short by its budget says that no plan is not proven") {
  Kitchen k;
  const Targets targets = k.recipe("gyudon");
  PlannerSettings settings;
  settings.max_expansions = 50;  // gyudon needs about 600
  const PlanResult result = OfflinePlanner(k.world, targets, settings).plan();
  CHECK_FALSE(result.solved());
  CHECK((result.status == PlanStatus::LimitReached));
  CHECK(result.expansions <= 50 + targets.scenes.size());
  CHECK(result.reason.find("search limit of 50 states") != std::string::npos);
}

TEST_CASE("a container's own pick may also pour out what is in it: the heuristic counts that pick once") {
  // The meat tray goes to the Workspace (scene 1), the beef into the rice bowl (scene 2). Picked
  // once, the tray pours the beef out on its way: 3 steps, both scenes reached by the last.
  Kitchen k;
  const Targets targets = Targets::parse(nlohmann::json::parse(R"({
    "recipe": "tray_and_beef", "title": "tray and beef",
    "scenes": [
      {"subtitle": "", "description": "the meat tray to the Workspace", "start": 0, "end": 1, "relevant": true,
       "targets": [{"object": "meat tray", "place": "Workspace"}]},
      {"subtitle": "", "description": "the beef into the rice bowl", "start": 1, "end": 2, "relevant": true,
       "targets": [{"object": "beef", "place": "rice bowl"}]}]})"),
                                         "tray_and_beef", k.library);
  for (const PlannerSettings::Mode which : {PlannerSettings::Mode::Shortest, PlannerSettings::Mode::Joint}) {
    const PlanResult result = OfflinePlanner(k.world, targets, mode(which)).plan();
    REQUIRE(result.solved());
    CHECK((result.status == PlanStatus::ProvenShortest));
    CHECK(result.plan.steps.size() == 3);
    CHECK(has_step(result.plan, "Pour | meat tray | Left hand | rice bowl", k.library));
    CHECK(k.validator.validate(result.plan).ok());
  }
}

TEST_CASE("six motions: stirs counted by windows of scenes: one Cook serves windows that overlap, not those that do not") {
  Kitchen k(test::kPaperMotions);
  struct Case {
    const char* json;
    size_t fewest, cooks;
  };
  // Overlapping: the beef and the seasoning may both be cooked by one Cook at scene 2: pan 2, tray 3
  // (pick, pour, put down for the sauce cup), sauce cup 2, spatula 1, Cook 1 = 9 steps.
  // Apart: the beef is cooked by scene 1, the seasoning mixed by scene 2 and cooked in scene 3, so
  // a Mix and two Cooks. The bowl must come to the Workspace for the left hand's sauce cup and is
  // picked again to pour: picks bowl twice, sauce cup, chopsticks, pan, tray, spatula (7), puts 5
  // (both hands hold something at the end), pours 3, stirs 3 = 18 steps.
  const Case cases[] = {
      {R"({"recipe": "cook_once", "title": "cook once", "scenes": [
        {"subtitle": "", "description": "the beef into the pan on the stove", "start": 0, "end": 1, "relevant": true,
         "targets": [{"object": "frying pan", "place": "stove"}, {"object": "beef", "place": "frying pan"}]},
        {"subtitle": "", "description": "the seasoning in, both cooked", "start": 1, "end": 2, "relevant": true,
         "targets": [{"object": "beef", "status": "cooked"},
                     {"object": "seasoning", "place": "frying pan", "status": "cooked"}]}]})",
       9, 1},
      {R"({"recipe": "cook_twice", "title": "cook twice", "scenes": [
        {"subtitle": "", "description": "the beef cooked in the pan", "start": 0, "end": 1, "relevant": true,
         "targets": [{"object": "frying pan", "place": "stove"},
                     {"object": "beef", "place": "frying pan", "status": "cooked"}]},
        {"subtitle": "", "description": "the seasoning mixed in the bowl", "start": 1, "end": 2, "relevant": true,
         "targets": [{"object": "seasoning", "place": "bowl", "status": "mixed"}]},
        {"subtitle": "", "description": "the seasoning cooked in the pan", "start": 2, "end": 3, "relevant": true,
         "targets": [{"object": "seasoning", "place": "frying pan", "status": "cooked"}]}]})",
       18, 2},
  };
  for (const Case& item : cases) {
    const Targets targets = Targets::parse(nlohmann::json::parse(item.json), "stirs", k.library);
    INFO(targets.recipe);
    CHECK(start_bound(k.world, targets) <= item.fewest);
    for (const PlannerSettings::Mode which : {PlannerSettings::Mode::Shortest, PlannerSettings::Mode::Joint}) {
      PlannerSettings settings = mode(which);
      settings.proof_expansions = 10'000;  // lookahead takes 20 steps apart; the proof needs about 3,000
      const PlanResult result = OfflinePlanner(k.world, targets, settings).plan();
      REQUIRE(result.solved());
      CHECK((result.status == PlanStatus::ProvenShortest));
      CHECK(result.plan.steps.size() == item.fewest);
      CHECK(k.validator.validate(result.plan).ok());
      size_t cooks = 0;
      for (const PlanStep& step : result.plan.steps) cooks += step.motion == "Cook" ? 1 : 0;
      CHECK(cooks == item.cooks);
    }
  }
}

TEST_CASE("a value that a pour also sets is no stir value: a pour that cooks counts once") {
  // A library with PourCook: tip the held container into one on a machine, its contents cooked on
  // the way. Then "cooked" is set by an action that is also a pour, so the stir windows leave it
  // out. Pan to the stove (2), meat tray picked and poured in cooking (2): 4 steps, not 5.
  nlohmann::json document = test::read_json(test::motion_library_file());
  document["motions"].push_back(nlohmann::json::parse(R"({
    "name": "PourCook", "description": "pour the held container into one on a machine, cooking what goes in",
    "variables": [{"name": "?object", "type": "container"}, {"name": "?hand", "type": "hand"},
                  {"name": "?to", "type": "container"}, {"name": "?machine", "type": "machine"}],
    "inputs": [{"node": "?hand", "require": {"holding": "?object", "reaches": "?to"}},
               {"node": "?object", "require": {"contents": {"not": "empty"}}},
               {"node": "?to", "require": {"place": "?machine"}}],
    "outputs": [{"contents_of": "?object", "set": {"place": "?to", "status": "cooked"}}],
    "manipulation": {"kind": "pour", "hand": "?hand", "object": "?object", "location": "?to"}})"));
  const MotionLibrary library = MotionLibrary::parse(document, "motion_library_pour_cook.json");
  const Environment environment = Environment::load(test::environment_file(), library);
  const World world(library, environment);
  const Targets targets = Targets::parse(nlohmann::json::parse(R"({
    "recipe": "pour_cook", "title": "pour and cook", "scenes": [
      {"subtitle": "", "description": "the beef cooked in the pan on the stove", "start": 0, "end": 1, "relevant": true,
       "targets": [{"object": "frying pan", "place": "stove"},
                   {"object": "beef", "place": "frying pan", "status": "cooked"}]}]})"),
                                         "pour_cook", library);
  CHECK(start_bound(world, targets) <= 4);
  for (const PlannerSettings::Mode which : {PlannerSettings::Mode::Shortest, PlannerSettings::Mode::Joint}) {
    const PlanResult result = OfflinePlanner(world, targets, mode(which)).plan();
    REQUIRE(result.solved());
    CHECK((result.status == PlanStatus::ProvenShortest));
    CHECK(result.plan.steps.size() == 4);
    CHECK(has_step(result.plan, "PourCook | meat tray | Left hand | frying pan | stove", library));
    CHECK(Validator(world).validate(result.plan).ok());
  }
}

TEST_CASE("Stir mixes with the spatula that Cook needs next: scrambled egg in 15 steps, proven, no chopsticks") {
  // With the paper's six motions the egg is beaten with the chopsticks (Mix in the bowl) and the
  // spatula picked later for the Cook: 17 steps. Stir beats it with the spatula, which stays in the
  // right hand for the Cook: the chopsticks' pick and put go.
  Kitchen k;
  const PlanResult result = OfflinePlanner(k.world, k.recipe("scrambled_egg")).plan();
  REQUIRE(result.solved());
  CHECK((result.status == PlanStatus::ProvenShortest));
  CHECK(result.plan.steps.size() == 15);
  CHECK(has_step(result.plan, "Stir | ", k.library));
  CHECK(has_step(result.plan, "| spatula", k.library));
  CHECK_FALSE(has_step(result.plan, "chopsticks", k.library));
  CHECK(k.validator.validate(result.plan).ok());
  const Kitchen paper(test::kPaperMotions);
  CHECK(OfflinePlanner(paper.world, paper.recipe("scrambled_egg")).plan().plan.steps.size() == 17);
}

TEST_CASE("a motion that needs a tool the kitchen lacks leaves the bounds as they are") {
  // Scoop and Spread move a container's contents with a held tool, the container itself in no
  // hand: in a kitchen with a ladle they break the premise that contents leave only from a hand.
  // This kitchen has no ladle, no butter knife, no peeler, turner or shaker, so the shipped
  // library's bound is that of the motions the kitchen can use.
  const Kitchen shipped;
  const Kitchen usable({"Pick", "Place", "Pour", "Cut", "Mix", "Cook", "Stir", "Open", "Close", "Turn on", "Turn off", "Crack"});
  for (const std::string& name : kRecipes) {
    INFO(name);
    CHECK(start_bound(shipped.world, shipped.recipe(name)) == start_bound(usable.world, usable.recipe(name)));
  }
  // With a ladle in the kitchen the premise is broken and the bound falls back: never above the
  // usable library's.
  nlohmann::json kitchen = test::read_json(test::environment_file());
  kitchen["objects"].push_back(nlohmann::json{{"name", "ladle"}, {"type", "tool"}, {"use", "scoop"}, {"place", "Right storage"}});
  const Environment with_ladle = Environment::parse(kitchen, "with_ladle.json", shipped.library);
  const World world(shipped.library, with_ladle);
  const Targets gyudon = Targets::load(test::targets_file("gyudon"), shipped.library);
  CHECK(start_bound(world, gyudon) < start_bound(usable.world, usable.recipe("gyudon")));
}
