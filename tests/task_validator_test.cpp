#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "planner/task/json_input.h"
#include "planner/task/validator.h"
#include "src/model/error.h"

using namespace foonkb;
using namespace foonkb::task;

namespace {

const std::string kData = std::string(FOONKB_SOURCE_DIR) + "/data";

struct Kitchen {
  MotionLibrary library = MotionLibrary::load(kData + "/motion_library.json");
  Environment environment = Environment::load(kData + "/environments/dual_ur3e.json", library);
  World world{library, environment};
  Validator validator{world};

  // Runs `prefix` (which must hold) then `step`; the mismatches of `step`, empty when it holds.
  std::vector<std::string> mismatches(const std::string& prefix, const std::string& step) {
    Plan plan = parse_plan_text(prefix + "\n" + step + "\n", "test", library);
    ValidationResult result = validator.validate(plan);
    if (result.ok()) return {};
    REQUIRE(result.failure->step == plan.steps.size() - 1);  // the prefix held
    std::vector<std::string> texts;
    for (const Mismatch& mismatch : result.failure->mismatches) texts.push_back(mismatch.text);
    if (texts.empty()) texts.push_back(result.failure->message);
    return texts;
  }
};

using Texts = std::vector<std::string>;

}  // namespace

TEST_CASE("Pick: passes, and each precondition broken alone gives its mismatch") {
  Kitchen k;
  CHECK(k.mismatches("", "Pick | knife | Right hand | Right storage").empty());
  CHECK(k.mismatches("Pick | chopsticks | Right hand | Right storage", "Pick | knife | Right hand | Right storage") ==
        Texts{"Right hand must be empty; it holds chopsticks"});
  CHECK(k.mismatches("", "Pick | knife | Right hand | Left storage") ==
        Texts{"knife must be in Left storage; it is in Right storage"});
  const std::string cut = "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | cutting board\n"
                          "Pick | knife | Right hand | Right storage\nCut | onion | Right hand | knife | cutting board";
  CHECK(k.mismatches(cut, "Pick | onion | Left hand | cutting board") == Texts{"onion must be one of none, whole; it is cut"});
}

TEST_CASE("Place: passes, and a hand that does not hold the object is named") {
  Kitchen k;
  CHECK(k.mismatches("Pick | knife | Right hand | Right storage", "Place | knife | Right hand | Workspace").empty());
  CHECK(k.mismatches("Pick | knife | Right hand | Right storage", "Place | knife | Left hand | Workspace") ==
        Texts{"Left hand must hold knife; it is empty"});
}

TEST_CASE("Pour: passes, wrong hand and empty container are each reported") {
  Kitchen k;
  CHECK(k.mismatches("Pick | meat tray | Left hand | Left storage", "Pour | meat tray | Left hand | frying pan").empty());
  CHECK(k.mismatches("Pick | meat tray | Left hand | Left storage", "Pour | meat tray | Right hand | frying pan") ==
        Texts{"Right hand must hold meat tray; it is empty"});
  CHECK(k.mismatches("Pick | bowl | Right hand | Right storage", "Pour | bowl | Right hand | plate") ==
        Texts{"bowl must not be empty; it is empty"});
}

TEST_CASE("Cut: passes, hand, tool use, board use, place and status each reported") {
  Kitchen k;
  const std::string ready = "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | cutting board\n";
  CHECK(k.mismatches(ready + "Pick | knife | Right hand | Right storage", "Cut | onion | Right hand | knife | cutting board").empty());
  CHECK(k.mismatches(ready + "Pick | knife | Right hand | Right storage", "Cut | onion | Left hand | knife | cutting board") ==
        Texts{"Left hand must hold knife; it is empty"});
  CHECK(k.mismatches(ready + "Pick | chopsticks | Right hand | Right storage",
                     "Cut | onion | Right hand | chopsticks | cutting board") == Texts{"chopsticks must be for cut; it is for mix"});
  CHECK(k.mismatches("Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | plate\nPick | knife | Right hand | Right storage",
                     "Cut | onion | Right hand | knife | plate") == Texts{"plate must be for cut on; it is for none"});
  CHECK(k.mismatches("Pick | knife | Right hand | Right storage", "Cut | onion | Right hand | knife | cutting board") ==
        Texts{"onion must be in cutting board; it is in Left storage"});
  CHECK(k.mismatches(ready + "Pick | knife | Right hand | Right storage\nCut | onion | Right hand | knife | cutting board",
                     "Cut | onion | Right hand | knife | cutting board") == Texts{"onion must be whole; it is cut"});
}

TEST_CASE("Mix: passes, hand, tool use, bowl use and emptiness each reported") {
  Kitchen k;
  const std::string sauce = "Pick | sauce cup | Left hand | Left storage\nPour | sauce cup | Left hand | bowl\n";
  CHECK(k.mismatches(sauce + "Pick | chopsticks | Right hand | Right storage", "Mix | bowl | Right hand | chopsticks").empty());
  CHECK(k.mismatches(sauce + "Pick | chopsticks | Right hand | Right storage", "Mix | bowl | Left hand | chopsticks") ==
        Texts{"Left hand must hold chopsticks; it holds sauce cup"});
  CHECK(k.mismatches(sauce + "Pick | knife | Right hand | Right storage", "Mix | bowl | Right hand | knife") ==
        Texts{"knife must be for mix; it is for cut"});
  CHECK(k.mismatches("Pick | sauce cup | Left hand | Left storage\nPour | sauce cup | Left hand | plate\nPick | chopsticks | Right hand | Right storage",
                     "Mix | plate | Right hand | chopsticks") == Texts{"plate must be for mix in; it is for none"});
  CHECK(k.mismatches("Pick | chopsticks | Right hand | Right storage", "Mix | bowl | Right hand | chopsticks") ==
        Texts{"bowl must not be empty; it is empty"});
}

TEST_CASE("Cook: passes, hand, tool use, place on the machine and emptiness each reported") {
  Kitchen k;
  const std::string pan = "Pick | frying pan | Right hand | Right storage\nPlace | frying pan | Right hand | stove\n";
  const std::string beef = "Pick | meat tray | Left hand | Left storage\nPour | meat tray | Left hand | frying pan\n"
                           "Place | meat tray | Left hand | Left storage\n";
  CHECK(k.mismatches(pan + beef + "Pick | spatula | Right hand | Right storage", "Cook | frying pan | Right hand | spatula | stove").empty());
  CHECK(k.mismatches(pan + beef + "Pick | spatula | Right hand | Right storage", "Cook | frying pan | Left hand | spatula | stove") ==
        Texts{"Left hand must hold spatula; it is empty"});
  CHECK(k.mismatches(pan + beef + "Pick | knife | Right hand | Right storage", "Cook | frying pan | Right hand | knife | stove") ==
        Texts{"knife must be for stir; it is for cut"});
  CHECK(k.mismatches(beef + "Pick | spatula | Right hand | Right storage", "Cook | frying pan | Right hand | spatula | stove") ==
        Texts{"frying pan must be in stove; it is in Right storage"});
  CHECK(k.mismatches(pan + "Pick | spatula | Right hand | Right storage", "Cook | frying pan | Right hand | spatula | stove") ==
        Texts{"frying pan must not be empty; it is empty"});
}

TEST_CASE("names, types and arity errors are failures of their own kind") {
  Kitchen k;
  auto failure_of = [&](const std::string& json) {
    Plan plan = parse_plan_json(json, "test.json", k.library);
    ValidationResult result = k.validator.validate(plan);
    REQUIRE_FALSE(result.ok());
    return *result.failure;
  };
  CHECK(failure_of(R"({"steps":[{"motion":"Stir","object":"bowl"}]})").kind == FailureKind::UnknownMotion);
  CHECK(failure_of(R"({"steps":[{"motion":"Pick","object":"spoon","hand":"Right hand","location":"Right storage"}]})").kind ==
        FailureKind::UnknownName);
  CHECK(failure_of(R"({"steps":[{"motion":"Pick","object":"knife","hand":"Right hand"}]})").kind == FailureKind::BadArguments);
  StepFailure type = failure_of(R"({"steps":[{"motion":"Pick","object":"knife","hand":"onion","location":"Right storage"}]})");
  CHECK(type.kind == FailureKind::WrongType);
  CHECK(type.mismatches.at(0).text == "?hand must be a hand; onion is an ingredient");
  CHECK(failure_of(R"({"steps":[{"motion":"Pour","object":"bowl","hand":"Right hand","to":"bowl"}]})").kind == FailureKind::SameThing);
  StepFailure held = failure_of(R"({"steps":[{"motion":"Pick","object":"knife","hand":"Right hand","location":"Right storage"},
                                              {"motion":"Pick","object":"bowl","hand":"Right hand","location":"Right storage"}]})");
  CHECK(held.step == 1);
  CHECK(feedback_text(held).find("Right hand must be empty; it holds knife") != std::string::npos);
}

TEST_CASE("plans round-trip between the JSON and the text form") {
  Kitchen k;
  Plan plan = parse_plan_text("# recipe: demo\n# scene 2\nPick | knife | Right hand | Right storage\n"
                              "Place | knife | Right hand | Workspace  # a comment\n", "t.txt", k.library);
  const std::string json = plan_to_json(plan, k.library);
  Plan again = parse_plan_json(json, "t.json", k.library);
  CHECK(plan_to_text(again, k.library) == plan_to_text(plan, k.library));
  CHECK(again.steps.at(1).scene == 2);
  CHECK(again.recipe == "demo");
  CHECK_THROWS_AS(parse_plan_text("Pick | knife | Right hand\n", "bad.txt", k.library), Error);
}

namespace {

std::string scratch_file(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(FOONKB_TEST_SCRATCH);
  const std::string path = std::string(FOONKB_TEST_SCRATCH) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string library_error(const std::string& edit_from, const std::string& edit_to) {
  std::string text = read_text_file(kData + "/motion_library.json");
  const size_t at = text.find(edit_from);
  REQUIRE(at != std::string::npos);
  text.replace(at, edit_from.size(), edit_to);
  try {
    MotionLibrary::load(scratch_file("library_edit.json", text));
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("library load checks name the entry") {
  CHECK(library_error(R"("name": "Place",)", R"("name": "pick",)").find("/motions/1/name: duplicate motion 'pick'") != std::string::npos);
  CHECK(library_error(R"({"node": "?hand", "require": {"holding": "?object"}})",
                      R"({"node": "?hand", "require": {"holding": "?thing"}})")
            .find("unknown variable ?thing") != std::string::npos);
  CHECK(library_error(R"({"node": "?object", "set": {"status": "cut"}})", R"({"node": "?object", "set": {"sharpness": "cut"}})")
            .find("/motions/3/outputs/0/set/sharpness: effect on attribute 'sharpness', which nobody declares") != std::string::npos);
  CHECK(library_error(R"("format": "foonkb-motion-library/1",)", R"("format": 7,)").find("/format") != std::string::npos);
}

TEST_CASE("a motion added to the library file is validated without code changes") {
  std::string text = read_text_file(kData + "/motion_library.json");
  const std::string stir = R"({"name": "Turn on", "variables": [{"name": "?object", "type": "machine"}, {"name": "?hand", "type": "hand"}],
      "inputs": [{"node": "?hand", "require": {"holding": "empty"}}, {"node": "?object", "require": {"power": "off"}}],
      "outputs": [{"node": "?object", "set": {"power": "on"}}]},
    )";
  text.replace(text.find(R"({
      "name": "Pick")"), 0, stir);
  text.replace(text.find(R"("attributes": [)") + 15, 0, R"({"name": "power", "values": ["off", "on"]},)");
  MotionLibrary library = MotionLibrary::load(scratch_file("library_turn_on.json", text));
  REQUIRE(library.find_motion("turn on"));
  Environment environment = Environment::load(kData + "/environments/dual_ur3e.json", library);
  World world(library, environment);
  Validator validator(world);
  Plan plan = parse_plan_text("Turn on | stove | Left hand\n", "t", library);
  CHECK(validator.validate(plan).ok());
  plan = parse_plan_text("Turn on | stove | Left hand\nTurn on | stove | Right hand\n", "t", library);
  ValidationResult twice = validator.validate(plan);
  REQUIRE_FALSE(twice.ok());
  CHECK(twice.failure->mismatches.at(0).text == "stove must be off; it is on");
}
