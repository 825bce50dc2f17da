#include <catch2/catch.hpp>

#include <filesystem>

#include "planner/task/json_input.h"
#include "planner/task/offline_planner.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::task;

namespace {

using Kitchen = test::SampleKitchen;

}  // namespace

TEST_CASE("names, types and arity errors are failures of their own kind") {
  Kitchen k;
  auto failure_of = [&](const std::string& json) {
    Plan plan = parse_plan_json(json, "test.json", k.library);
    ValidationResult result = k.validator.validate(plan);
    REQUIRE_FALSE(result.ok());
    return *result.failure;
  };
  CHECK(failure_of(R"({"steps":[{"motion":"Knead","object":"bowl"}]})").kind == FailureKind::UnknownMotion);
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

std::string library_error(const std::string& edit_from, const std::string& edit_to) {
  std::string text = read_file(test::motion_library_file());
  const size_t at = text.find(edit_from);
  REQUIRE(at != std::string::npos);
  text.replace(at, edit_from.size(), edit_to);
  try {
    MotionLibrary::load(test::write_scratch_file("library_edit.json", text));
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("library load checks name the entry") {
  CHECK(library_error(R"("name": "Place",)", R"("name": "pick",)").find("/motions/1/name: duplicate motion 'pick'") != std::string::npos);
  CHECK(library_error(R"({"node": "?hand", "require": {"holding": "?object", "reaches": "?location"}})",
                      R"({"node": "?hand", "require": {"holding": "?thing", "reaches": "?location"}})")
            .find("unknown variable ?thing") != std::string::npos);
  // reaches: a hand's, of one thing that stands somewhere.
  CHECK(library_error(R"({"node": "?object", "require": {"contents": {"not": "empty"}}})",
                      R"({"node": "?object", "require": {"reaches": "?to"}})")
            .find("/motions/2/inputs/1/require/reaches: ?object may be bound to things that have no reaches") != std::string::npos);
  CHECK(library_error(R"("reaches": "?to")", R"("reaches": "?hand")")
            .find("/motions/2/inputs/0/require/reaches: ?hand may be bound to a hand, which stands in no region") !=
        std::string::npos);
  CHECK(library_error(R"("reaches": "?to")", R"("reaches": {"not": "?to"})")
            .find("/motions/2/inputs/0/require/reaches") != std::string::npos);
  CHECK(library_error(R"({"node": "?object", "set": {"place": "?hand"}})", R"({"node": "?hand", "set": {"reaches": "?location"}})")
            .find("/motions/0/outputs/0/set/reaches: an effect cannot set reaches: it is fixed by the environment") !=
        std::string::npos);
  CHECK(library_error(R"({"node": "?object", "set": {"status": "cut"}})", R"({"node": "?object", "set": {"sharpness": "cut"}})")
            .find("/motions/3/outputs/0/set/sharpness: effect on attribute 'sharpness', which nobody declares") != std::string::npos);
  CHECK(library_error(R"("format": "foonkb-motion-library/1",)", R"("format": 7,)").find("/format") != std::string::npos);
}

TEST_CASE("a hand's reach names regions of the kitchen, and absent reaches every region") {
  const MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  const std::string file = test::environment_file().string();
  nlohmann::json kitchen = read_json_file(file);
  kitchen["hands"][1]["reaches"] = {"Right storage", "Top shelf"};
  try {
    Environment::parse(kitchen, "edited.json", library);
    FAIL("an unknown region in reaches was accepted");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(std::string(error.what()).find("edited.json: /hands/1/reaches/1: Right hand reaches 'Top shelf', which is not a region") !=
          std::string::npos);
  }
  kitchen["hands"][1]["reaches"] = {"Right storage", "cutting board"};
  CHECK_THROWS_AS(Environment::parse(kitchen, "edited.json", library), Error);

  // Without "reaches" a hand works everywhere: the left hand may pick from the Right storage.
  kitchen["hands"][0].erase("reaches");
  kitchen["hands"][1].erase("reaches");
  const Environment everywhere = Environment::parse(kitchen, "edited.json", library);
  CHECK_FALSE(everywhere.to_json()["hands"][0].contains("reaches"));
  const World world(library, everywhere);
  CHECK(Validator(world).validate(parse_plan_text("Pick | knife | Left hand | Right storage\n", "t", library)).ok());

  // The shipped kitchen: the left arm cannot reach the Right storage, and says what it reaches.
  const Environment shipped = Environment::load(file, library);
  CHECK(shipped.to_json()["hands"][0]["reaches"] == nlohmann::json({"Left storage", "Workspace"}));
  const World arms(library, shipped);
  const ValidationResult far = Validator(arms).validate(parse_plan_text("Pick | knife | Left hand | Right storage\n", "t", library));
  REQUIRE_FALSE(far.ok());
  REQUIRE(far.failure->mismatches.size() == 1);
  CHECK(far.failure->mismatches[0].attribute == "reaches");
  CHECK(far.failure->mismatches[0].expected == "reaches Right storage");
  CHECK(far.failure->mismatches[0].actual == "Left storage, Workspace");
  CHECK(feedback_text(*far.failure).find("Left hand cannot reach Right storage; it reaches Left storage, Workspace") !=
        std::string::npos);
}

TEST_CASE("an object's reached_by: only those hands reach it where it starts, the planner and the validator alike") {
  // The shipped kitchen with the onion on the Workspace's left end, where (as the kitchen says) only
  // the left arm gets down to it. Expected by hand: the right hand's pick is refused with the hand
  // that does reach it; the left hand's holds; once the onion is on the cutting board, which no
  // reached_by limits, the right hand may take it from there; the planner's pick is the left hand's.
  const MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  nlohmann::json document = read_json_file(test::environment_file().string());
  size_t onion = 0;
  for (size_t i = 0; i < document["objects"].size(); ++i)
    if (document["objects"][i]["name"] == "onion") onion = i;
  document["objects"][onion]["place"] = "Workspace";
  document["objects"][onion]["position"] = {-0.2, 0.3, 0.01};
  document["objects"][onion]["reached_by"] = {"Left hand"};
  const Environment kitchen = Environment::parse(document, "onion_left.json", library);
  CHECK(kitchen.to_json()["objects"][onion]["reached_by"] == nlohmann::json({"Left hand"}));
  const World world(library, kitchen);
  const Validator validator(world);

  const ValidationResult right = validator.validate(parse_plan_text("Pick | onion | Right hand | Workspace\n", "t", library));
  REQUIRE_FALSE(right.ok());
  REQUIRE(right.failure->mismatches.size() == 1);
  CHECK(right.failure->mismatches[0].attribute == "reaches");
  CHECK(right.failure->mismatches[0].expected == "reaches onion");
  CHECK(right.failure->mismatches[0].actual == "Left hand reaches it there");
  CHECK(feedback_text(*right.failure).find("Right hand cannot reach onion at Workspace; Left hand reaches it there") !=
        std::string::npos);
  CHECK(validator.validate(parse_plan_text("Pick | onion | Left hand | Workspace\n", "t", library)).ok());
  CHECK(validator
            .validate(parse_plan_text("Pick | onion | Left hand | Workspace\n"
                                      "Place | onion | Left hand | cutting board\n"
                                      "Pick | onion | Right hand | cutting board\n",
                                      "t", library))
            .ok());

  const Targets targets = Targets::parse(
      nlohmann::json::parse(R"({"recipe": "onion to the board", "scenes": [{"description": "the onion on the board",
                                 "start": 0, "end": 1, "relevant": true, "targets": [{"object": "onion", "place": "cutting board"}]}]})"),
      "targets.json", library);
  const PlanResult planned = OfflinePlanner(world, targets).plan();
  REQUIRE(planned.solved());
  REQUIRE(planned.plan.steps.size() == 2);
  CHECK(planned.plan.steps[0].motion == "Pick");
  REQUIRE(planned.plan.steps[0].argument("hand"));
  CHECK(*planned.plan.steps[0].argument("hand") == "Left hand");

  // A kitchen names hands that exist, and reached_by only for a thing standing on a region.
  nlohmann::json unknown = document;
  unknown["objects"][onion]["reached_by"] = {"Left hnad"};
  try {
    Environment::parse(unknown, "edited.json", library);
    FAIL("an unknown hand in reached_by was accepted");
  } catch (const Error& error) {
    CHECK(std::string(error.what()).find("edited.json: /objects/" + std::to_string(onion) +
                                         "/reached_by/0: 'Left hnad' is not a hand of this kitchen") != std::string::npos);
  }
  nlohmann::json inside = read_json_file(test::environment_file().string());
  for (nlohmann::json& object : inside["objects"])
    if (object["name"] == "beef") object["reached_by"] = {"Left hand"};
  CHECK_THROWS_AS(Environment::parse(inside, "edited.json", library), Error);
}

TEST_CASE("a motion added to the library file is validated without code changes") {
  std::string text = read_file(test::motion_library_file());
  const std::string lock = R"({"name": "Lock", "variables": [{"name": "?object", "type": "machine"}, {"name": "?hand", "type": "hand"}],
      "inputs": [{"node": "?hand", "require": {"holding": "empty"}}, {"node": "?object", "require": {"lock": "unlocked"}}],
      "outputs": [{"node": "?object", "set": {"lock": "locked"}}],
      "manipulation": {"kind": "press", "hand": "?hand", "object": "?object"}},
    )";
  text.replace(text.find(R"({
      "name": "Pick")"), 0, lock);
  text.replace(text.find(R"("attributes": [)") + 15, 0, R"({"name": "lock", "values": ["unlocked", "locked"]},)");
  MotionLibrary library = MotionLibrary::load(test::write_scratch_file("library_lock.json", text));
  REQUIRE(library.find_motion("lock"));
  Environment environment = Environment::load(test::environment_file(), library);
  World world(library, environment);
  Validator validator(world);
  Plan plan = parse_plan_text("Lock | stove | Left hand\n", "t", library);
  CHECK(validator.validate(plan).ok());
  plan = parse_plan_text("Lock | stove | Left hand\nLock | stove | Right hand\n", "t", library);
  ValidationResult twice = validator.validate(plan);
  REQUIRE_FALSE(twice.ok());
  CHECK(twice.failure->mismatches.at(0).text == "stove must be unlocked; it is locked");
}
