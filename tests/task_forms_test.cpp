#include <catch2/catch.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "planner/task/environment.h"
#include "planner/task/offline_planner.h"
#include "planner/task/targets.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/error.h"
#include "tests/support/project_files.h"

using namespace foonkb;
using namespace foonkb::task;
using nlohmann::json;

namespace {

// Two hands over one table; water stands in a jug, an empty bowl beside it.
json jug_kitchen() {
  return json::parse(R"({
    "name": "jug kitchen",
    "regions": [{"name": "Workspace"}],
    "hands": [{"name": "Left hand", "arm": "left"}, {"name": "Right hand", "arm": "right"}],
    "objects": [
      {"name": "jug", "type": "container", "place": "Workspace"},
      {"name": "water", "type": "ingredient", "place": "jug"},
      {"name": "bowl", "type": "container", "place": "Workspace"},
      {"name": "butter", "type": "ingredient", "place": "Workspace"}
    ]})");
}

struct JugKitchen {
  explicit JugKitchen(const json& document = jug_kitchen())
      : library(MotionLibrary::load(test::motion_library_file())),
        environment(Environment::parse(document, "jug.json", library)),
        world(library, environment),
        validator(world) {}
  MotionLibrary library;
  Environment environment;
  World world;
  Validator validator;

  ValidationResult validate(const std::string& steps) const {
    return validator.validate(parse_plan_json(R"({"steps":[)" + steps + "]}", "plan.json", library));
  }
};

const std::string kPickWater = R"({"motion":"Pick","object":"water","hand":"Left hand","location":"jug"})";

}  // namespace

TEST_CASE("forms: an ingredient's form comes from its name, and the inferred ones are listed") {
  JugKitchen k;
  CHECK(k.environment.find_object("water")->form == PhysicalForm::Liquid);
  CHECK(k.environment.find_object("water")->form_inferred);
  CHECK(k.environment.find_object("butter")->form == PhysicalForm::Paste);
  CHECK(k.environment.find_object("jug")->form == PhysicalForm::Solid);
  CHECK_FALSE(k.environment.find_object("jug")->form_inferred);
  CHECK(k.environment.inferred_forms() == std::vector<std::string>{"water (liquid)", "butter (paste)"});
}

TEST_CASE("forms: picking water fails naming the liquid and its jug, in the LLM feedback too") {
  JugKitchen k;
  const ValidationResult result = k.validate(kPickWater);
  REQUIRE_FALSE(result.ok());
  const StepFailure& failure = *result.failure;
  CHECK(failure.kind == FailureKind::Precondition);
  REQUIRE(failure.mismatches.size() == 1);
  CHECK(failure.mismatches[0].attribute == "form");
  CHECK(failure.mismatches[0].expected == "solid");
  CHECK(failure.mismatches[0].actual == "liquid");
  CHECK(failure.mismatches[0].text == "water is a liquid: it cannot be grasped; pour its jug");
  CHECK(feedback_text(failure).find("water is a liquid: it cannot be grasped; pour its jug") != std::string::npos);

  const ValidationResult paste = k.validate(R"({"motion":"Pick","object":"butter","hand":"Left hand","location":"Workspace"})");
  REQUIRE_FALSE(paste.ok());
  CHECK(paste.failure->message == "butter is a paste: it cannot be grasped; scoop it with a tool");
  // The jug itself is solid: picking and pouring it holds.
  CHECK(k.validate(R"({"motion":"Pick","object":"jug","hand":"Left hand","location":"Workspace"},
                     {"motion":"Pour","object":"jug","hand":"Left hand","to":"bowl"})").ok());
}

TEST_CASE("forms: the offline planner pours the water instead of picking it") {
  JugKitchen k;
  const Targets targets = Targets::parse(
      json::parse(R"({"recipe": "water", "scenes": [{"start": 0, "end": 1, "relevant": true, "targets": [{"object": "water", "place": "bowl"}]}]})"), "targets.json",
      k.library);
  const PlanResult result = OfflinePlanner(k.world, targets).plan();
  REQUIRE(result.solved());
  const std::string text = plan_to_text(result.plan, k.library);
  INFO(text);
  CHECK(text.find("Pour | jug") != std::string::npos);
  CHECK(text.find("Pick | water") == std::string::npos);
  CHECK(k.validator.validate(result.plan).ok());
}

TEST_CASE("forms: a kitchen's form overrides the table") {
  json document = jug_kitchen();
  document["objects"][1]["form"] = "solid";  // frozen water, say
  JugKitchen k(document);
  CHECK_FALSE(k.environment.find_object("water")->form_inferred);
  CHECK(k.environment.inferred_forms() == std::vector<std::string>{"butter (paste)"});
  CHECK(k.validate(kPickWater).ok());
  CHECK(k.environment.to_json()["objects"][1]["form"] == "solid");
}

TEST_CASE("forms: a form that is not a form is refused with the file and the JSON path") {
  json document = jug_kitchen();
  document["objects"][1]["form"] = "gas";
  const MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  try {
    Environment::parse(document, "jug.json", library);
    FAIL("no error");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    const std::string message = error.what();
    INFO(message);
    CHECK(message.find("jug.json") != std::string::npos);
    CHECK(message.find("/objects/1/form") != std::string::npos);
  }
}
