// Every motion of the library: a passing instance, and for every precondition an instance that
// breaks exactly it and gets exactly that mismatch back. The last case checks the table against the
// library file, so a precondition added to the library without a case here fails the test.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planner/task/json_input.h"
#include "planner/task/validator.h"
#include "tests/support/project_files.h"

using namespace foonkb::task;

namespace {


struct Instance {
  std::string prefix;    // steps that hold and set the scene up
  std::string step;      // the step under test
  std::string mismatch;  // the one expected mismatch, empty when the step holds
  std::vector<std::pair<std::string, std::string>> moved = {};  // kitchen edits: object, new place
};

const std::string kOnionOnBoard = "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | cutting board\n";
const std::string kKnife = "Pick | knife | Right hand | Right storage\n";
// The bowl is in the Right storage, which the left arm cannot reach: the right hand brings it to
// the Workspace first.
const std::string kSauceInBowl = "Pick | bowl | Right hand | Right storage\nPlace | bowl | Right hand | Workspace\n"
                                 "Pick | sauce cup | Left hand | Left storage\nPour | sauce cup | Left hand | bowl\n";
const std::string kPanOnStove = "Pick | frying pan | Right hand | Right storage\nPlace | frying pan | Right hand | stove\n";
const std::string kPanOnWorkspace = "Pick | frying pan | Right hand | Right storage\nPlace | frying pan | Right hand | Workspace\n";
const std::string kBeefInPan = "Pick | meat tray | Left hand | Left storage\nPour | meat tray | Left hand | frying pan\n"
                               "Place | meat tray | Left hand | Left storage\n";
const std::string kSpatula = "Pick | spatula | Right hand | Right storage\n";
// Handed over through the Workspace: what one arm's storage holds, in the other hand.
const std::string kSauceCupToRight = "Pick | sauce cup | Left hand | Left storage\nPlace | sauce cup | Left hand | Workspace\n"
                                     "Pick | sauce cup | Right hand | Workspace\n";
const std::string kChopsticksToLeft = "Pick | chopsticks | Right hand | Right storage\nPlace | chopsticks | Right hand | Workspace\n"
                                      "Pick | chopsticks | Left hand | Workspace\n";

const std::vector<Instance> kInstances = {
    {"", "Pick | knife | Right hand | Right storage", ""},
    {"Pick | chopsticks | Right hand | Right storage", "Pick | knife | Right hand | Right storage",
     "Right hand must be empty; it holds chopsticks"},
    {"", "Pick | knife | Right hand | Workspace", "knife must be in Workspace; it is in Right storage"},
    {kOnionOnBoard + kKnife + "Cut | onion | Right hand | knife | cutting board", "Pick | onion | Left hand | cutting board",
     "onion must be one of none, whole; it is cut"},
    {"", "Pick | knife | Left hand | Right storage", "Left hand cannot reach Right storage; it reaches Left storage, Workspace"},

    {kKnife, "Place | knife | Right hand | Workspace", ""},
    {kKnife, "Place | knife | Left hand | Workspace", "Left hand must hold knife; it is empty"},
    {kKnife, "Place | knife | Right hand | Left storage", "Right hand cannot reach Left storage; it reaches Right storage, Workspace"},

    {kPanOnStove + "Pick | meat tray | Left hand | Left storage", "Pour | meat tray | Left hand | frying pan", ""},
    {"Pick | meat tray | Left hand | Left storage", "Pour | meat tray | Right hand | frying pan",
     "Right hand must hold meat tray; it is empty"},
    {"Pick | bowl | Right hand | Right storage", "Pour | bowl | Right hand | plate", "bowl must not be empty; it is empty"},
    {"Pick | meat tray | Left hand | Left storage", "Pour | meat tray | Left hand | frying pan",
     "Left hand cannot reach Right storage (where frying pan is); it reaches Left storage, Workspace"},

    {kOnionOnBoard + kKnife, "Cut | onion | Right hand | knife | cutting board", ""},
    {kOnionOnBoard + kKnife, "Cut | onion | Left hand | knife | cutting board", "Left hand must hold knife; it is empty"},
    {kOnionOnBoard + "Pick | chopsticks | Right hand | Right storage", "Cut | onion | Right hand | chopsticks | cutting board",
     "chopsticks must be for cut; it is for mix"},
    {kPanOnStove + "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | frying pan\n" + kKnife,
     "Cut | onion | Right hand | knife | frying pan", "frying pan must be for cut on; it is for none"},
    {kKnife, "Cut | onion | Right hand | knife | cutting board", "onion must be in cutting board; it is in Left storage"},
    {kOnionOnBoard + kKnife + "Cut | onion | Right hand | knife | cutting board", "Cut | onion | Right hand | knife | cutting board",
     "onion must be whole; it is cut"},
    {"Pick | cutting board | Left hand | Workspace\nPlace | cutting board | Left hand | Left storage\n" + kOnionOnBoard + kKnife,
     "Cut | onion | Right hand | knife | cutting board",
     "Right hand cannot reach Left storage (where cutting board is); it reaches Right storage, Workspace"},

    {kSauceInBowl + "Pick | chopsticks | Right hand | Right storage", "Mix | bowl | Right hand | chopsticks", ""},
    {kSauceInBowl + "Pick | chopsticks | Right hand | Right storage", "Mix | bowl | Left hand | chopsticks",
     "Left hand must hold chopsticks; it holds sauce cup"},
    {kSauceInBowl + kKnife, "Mix | bowl | Right hand | knife", "knife must be for mix; it is for cut"},
    {kPanOnStove + "Pick | sauce cup | Left hand | Left storage\nPour | sauce cup | Left hand | frying pan\n"
                   "Pick | chopsticks | Right hand | Right storage",
     "Mix | frying pan | Right hand | chopsticks", "frying pan must be for mix in; it is for none"},
    {"Pick | chopsticks | Right hand | Right storage", "Mix | bowl | Right hand | chopsticks", "bowl must not be empty; it is empty"},
    {kSauceCupToRight + "Pour | sauce cup | Right hand | bowl\nPlace | sauce cup | Right hand | Workspace\n" + kChopsticksToLeft,
     "Mix | bowl | Left hand | chopsticks",
     "Left hand cannot reach Right storage (where bowl is); it reaches Left storage, Workspace"},

    {kPanOnStove + kBeefInPan + kSpatula, "Cook | frying pan | Right hand | spatula | stove", ""},
    {kPanOnStove + kBeefInPan + kSpatula, "Cook | frying pan | Left hand | spatula | stove", "Left hand must hold spatula; it is empty"},
    {kPanOnStove + kBeefInPan + kKnife, "Cook | frying pan | Right hand | knife | stove", "knife must be for stir; it is for cut"},
    {kPanOnWorkspace + kBeefInPan + kSpatula, "Cook | frying pan | Right hand | spatula | stove",
     "frying pan must be in stove; it is in Workspace"},
    {kPanOnStove + kSpatula, "Cook | frying pan | Right hand | spatula | stove", "frying pan must not be empty; it is empty"},
    // The one machine stands on the Workspace, which both arms reach: this kitchen has the stove
    // in the Right storage, so that the left hand, given the spatula, cannot cook on it.
    {kPanOnStove + kSauceCupToRight + "Pour | sauce cup | Right hand | frying pan\nPlace | sauce cup | Right hand | Workspace\n"
                   "Pick | spatula | Right hand | Right storage\nPlace | spatula | Right hand | Workspace\n"
                   "Pick | spatula | Left hand | Workspace",
     "Cook | frying pan | Left hand | spatula | stove",
     "Left hand cannot reach Right storage (where stove is); it reaches Left storage, Workspace",
     {{"stove", "Right storage"}}},
};

}  // namespace

TEST_CASE("every motion has a passing instance and every precondition an instance breaking exactly it") {
  const MotionLibrary library = MotionLibrary::load(foonkb::test::motion_library_file());
  const std::string kitchen_file = foonkb::test::environment_file().string();
  const nlohmann::json kitchen = foonkb::read_json_file(kitchen_file);
  std::set<std::string> passing, broken;
  for (const Instance& instance : kInstances) {
    INFO(instance.prefix << instance.step);
    nlohmann::json edited = kitchen;
    for (const auto& [object, place] : instance.moved)
      for (nlohmann::json& entry : edited["objects"])
        if (entry["name"] == object) entry["place"] = place;
    const Environment environment = Environment::parse(edited, kitchen_file, library);
    const World world(library, environment);
    const Validator validator(world);
    const Plan plan = parse_plan_text(instance.prefix + "\n" + instance.step + "\n", "instance", library);
    const ValidationResult result = validator.validate(plan);
    if (instance.mismatch.empty()) {
      CHECK(result.ok());
      passing.insert(plan.steps.back().motion);
      continue;
    }
    REQUIRE_FALSE(result.ok());
    REQUIRE(result.failure->step == plan.steps.size() - 1);  // the prefix held
    CHECK(result.failure->kind == FailureKind::Precondition);
    REQUIRE(result.failure->mismatches.size() == 1);
    const Mismatch& mismatch = result.failure->mismatches.front();
    CHECK(mismatch.text == instance.mismatch);
    CHECK_FALSE(mismatch.expected.empty());
    CHECK_FALSE(mismatch.actual.empty());
    CHECK(feedback_text(*result.failure).find(instance.mismatch) != std::string::npos);
    broken.insert(mismatch.condition);
  }
  REQUIRE_FALSE(library.motions().empty());
  for (const Motion& motion : library.motions()) {
    INFO(motion.name);
    CHECK(passing.count(motion.name) == 1);
    for (const Condition& condition : motion.conditions) {
      INFO(condition.path);
      CHECK(broken.count(condition.path) == 1);
    }
  }
}
