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

// Things the shipped kitchen lacks, added for the motions that need them: a ladle, a peeler, a
// turner and a butter knife; a salt shaker, a jam jar, a pot with its lid on; a whole duck egg
// and bread (no status stated: none).
const char* const kExtraObjects = R"([
  {"name": "ladle", "type": "tool", "use": "scoop", "place": "Right storage"},
  {"name": "peeler", "type": "tool", "use": "peel", "place": "Right storage"},
  {"name": "turner", "type": "tool", "use": "flip", "place": "Right storage"},
  {"name": "butter knife", "type": "tool", "use": "spread", "place": "Right storage"},
  {"name": "pot", "type": "container", "place": "Right storage", "attributes": {"lid": "closed"}},
  {"name": "salt shaker", "type": "container", "use": "sprinkle", "place": "Left storage", "contents": ["salt"]},
  {"name": "salt", "type": "ingredient", "place": "salt shaker"},
  {"name": "jam jar", "type": "container", "place": "Left storage", "contents": ["jam"]},
  {"name": "jam", "type": "ingredient", "place": "jam jar"},
  {"name": "duck egg", "type": "ingredient", "place": "Left storage", "status": "whole"},
  {"name": "bread", "type": "ingredient", "place": "Left storage"}
])";
const std::string kBowlOnWorkspace = "Pick | bowl | Right hand | Right storage\nPlace | bowl | Right hand | Workspace\n";
const std::string kSpatulaToLeft = "Pick | spatula | Right hand | Right storage\nPlace | spatula | Right hand | Workspace\n"
                                   "Pick | spatula | Left hand | Workspace\n";
const std::string kLadleToLeft = "Pick | ladle | Right hand | Right storage\nPlace | ladle | Right hand | Workspace\n"
                                 "Pick | ladle | Left hand | Workspace\n";
// The sauce in the bowl, which stays in the Right storage.
const std::string kSauceInStoredBowl = kSauceCupToRight + "Pour | sauce cup | Right hand | bowl\nPlace | sauce cup | Right hand | Workspace\n";
const std::string kBoardToLeft = "Pick | cutting board | Left hand | Workspace\nPlace | cutting board | Left hand | Left storage\n";
const std::string kBreadOnBoard = "Pick | bread | Left hand | Left storage\nPlace | bread | Left hand | cutting board\n";
const std::string kJamOnWorkspace = "Pick | jam jar | Left hand | Left storage\nPlace | jam jar | Left hand | Workspace\n";
const std::string kLadle = "Pick | ladle | Right hand | Right storage\n";
const std::string kPeeler = "Pick | peeler | Right hand | Right storage\n";
const std::string kTurner = "Pick | turner | Right hand | Right storage\n";
const std::string kButterKnife = "Pick | butter knife | Right hand | Right storage\n";
const std::string kShaker = "Pick | salt shaker | Left hand | Left storage\n";
const std::string kLeftReach = "Left hand cannot reach Right storage (where ";
const std::string kRightReach = "Right hand cannot reach Left storage (where ";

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
     "onion must be one of none, whole, raw, peeled; it is cut"},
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

    {kSauceInBowl + kSpatula, "Stir | bowl | Right hand | spatula", ""},
    {kSauceInBowl + kSpatula, "Stir | bowl | Left hand | spatula", "Left hand must hold spatula; it holds sauce cup"},
    {kSauceInStoredBowl + kSpatulaToLeft, "Stir | bowl | Left hand | spatula",
     kLeftReach + "bowl is); it reaches Left storage, Workspace"},
    {kSauceInBowl + kKnife, "Stir | bowl | Right hand | knife", "knife must be for stir; it is for cut"},
    {kSpatula, "Stir | bowl | Right hand | spatula", "bowl must not be empty; it is empty"},

    {kSauceInBowl + kLadle, "Scoop | bowl | Right hand | ladle | cutting board", ""},
    {kSauceInBowl + kLadle, "Scoop | bowl | Left hand | ladle | cutting board", "Left hand must hold ladle; it holds sauce cup"},
    {kSauceInStoredBowl + kLadleToLeft, "Scoop | bowl | Left hand | ladle | cutting board",
     kLeftReach + "bowl is); it reaches Left storage, Workspace"},
    {kSauceInBowl + kLadle, "Scoop | bowl | Right hand | ladle | egg cup",
     kRightReach + "egg cup is); it reaches Right storage, Workspace"},
    {kSauceInBowl + kKnife, "Scoop | bowl | Right hand | knife | cutting board", "knife must be for scoop; it is for cut"},
    {kLadle, "Scoop | bowl | Right hand | ladle | cutting board", "bowl must not be empty; it is empty"},

    {kShaker, "Sprinkle | salt shaker | Left hand | cutting board", ""},
    {kShaker, "Sprinkle | salt shaker | Right hand | cutting board", "Right hand must hold salt shaker; it is empty"},
    {kShaker, "Sprinkle | salt shaker | Left hand | plate", kLeftReach + "plate is); it reaches Left storage, Workspace"},
    {"Pick | sauce cup | Left hand | Left storage", "Sprinkle | sauce cup | Left hand | cutting board",
     "sauce cup must be for sprinkle; it is for none"},
    {kShaker + "Sprinkle | salt shaker | Left hand | cutting board", "Sprinkle | salt shaker | Left hand | cutting board",
     "salt shaker must not be empty; it is empty"},

    {"", "Open | pot | Right hand", ""},
    {kKnife, "Open | pot | Right hand", "Right hand must be empty; it holds knife"},
    {"", "Open | pot | Left hand", kLeftReach + "pot is); it reaches Left storage, Workspace"},
    {"Open | pot | Right hand", "Open | pot | Right hand", "pot must be closed; it is open"},

    {"Open | pot | Right hand", "Close | pot | Right hand", ""},
    {"Open | pot | Right hand\n" + kKnife, "Close | pot | Right hand", "Right hand must be empty; it holds knife"},
    {"Open | pot | Right hand", "Close | pot | Left hand", kLeftReach + "pot is); it reaches Left storage, Workspace"},
    {"", "Close | pot | Right hand", "pot must not be closed; it is closed"},

    {"", "Turn on | stove | Left hand", ""},
    {"Pick | onion | Left hand | Left storage", "Turn on | stove | Left hand", "Left hand must be empty; it holds onion"},
    {"", "Turn on | stove | Left hand", kLeftReach + "stove is); it reaches Left storage, Workspace", {{"stove", "Right storage"}}},
    {"Turn on | stove | Left hand", "Turn on | stove | Left hand", "stove must not be on; it is on"},

    {"Turn on | stove | Left hand", "Turn off | stove | Left hand", ""},
    {"Turn on | stove | Left hand\nPick | onion | Left hand | Left storage", "Turn off | stove | Left hand",
     "Left hand must be empty; it holds onion"},
    {"Turn on | stove | Right hand", "Turn off | stove | Left hand", kLeftReach + "stove is); it reaches Left storage, Workspace",
     {{"stove", "Right storage"}}},
    {"", "Turn off | stove | Left hand", "stove must be on; it is off"},

    {kOnionOnBoard + kPeeler, "Peel | onion | Right hand | peeler | cutting board", ""},
    {kOnionOnBoard + kPeeler, "Peel | onion | Left hand | peeler | cutting board", "Left hand must hold peeler; it is empty"},
    {kBoardToLeft + kOnionOnBoard + kPeeler, "Peel | onion | Right hand | peeler | cutting board",
     kRightReach + "cutting board is); it reaches Right storage, Workspace"},
    {kOnionOnBoard + kKnife, "Peel | onion | Right hand | knife | cutting board", "knife must be for peel; it is for cut"},
    {kPanOnStove + "Pick | onion | Left hand | Left storage\nPlace | onion | Left hand | frying pan\n" + kPeeler,
     "Peel | onion | Right hand | peeler | frying pan", "frying pan must be for cut on; it is for none"},
    {kPeeler, "Peel | onion | Right hand | peeler | cutting board", "onion must be in cutting board; it is in Left storage"},
    {kOnionOnBoard + kPeeler + "Peel | onion | Right hand | peeler | cutting board", "Peel | onion | Right hand | peeler | cutting board",
     "onion must be one of none, whole, raw; it is peeled"},

    {kBowlOnWorkspace + "Pick | duck egg | Left hand | Left storage", "Crack | duck egg | Left hand | bowl", ""},
    {kBowlOnWorkspace + "Pick | duck egg | Left hand | Left storage", "Crack | duck egg | Right hand | bowl",
     "Right hand must hold duck egg; it is empty"},
    {"Pick | duck egg | Left hand | Left storage", "Crack | duck egg | Left hand | bowl",
     kLeftReach + "bowl is); it reaches Left storage, Workspace"},
    {kBowlOnWorkspace + "Pick | bread | Left hand | Left storage", "Crack | bread | Left hand | bowl",
     "bread must be one of whole, raw; it is none"},

    {kOnionOnBoard + kTurner, "Flip | onion | Right hand | turner | cutting board", ""},
    {kOnionOnBoard + kTurner, "Flip | onion | Left hand | turner | cutting board", "Left hand must hold turner; it is empty"},
    {kBoardToLeft + kOnionOnBoard + kTurner, "Flip | onion | Right hand | turner | cutting board",
     kRightReach + "cutting board is); it reaches Right storage, Workspace"},
    {kOnionOnBoard + kKnife, "Flip | onion | Right hand | knife | cutting board", "knife must be for flip; it is for cut"},
    {kTurner, "Flip | onion | Right hand | turner | cutting board", "onion must be in cutting board; it is in Left storage"},
    {kOnionOnBoard + kTurner + "Flip | onion | Right hand | turner | cutting board", "Flip | onion | Right hand | turner | cutting board",
     "onion must not be turned; it is turned"},

    {kJamOnWorkspace + kBreadOnBoard + kButterKnife, "Spread | jam jar | Right hand | butter knife | bread", ""},
    {kJamOnWorkspace + kBreadOnBoard + kButterKnife, "Spread | jam jar | Left hand | butter knife | bread",
     "Left hand must hold butter knife; it is empty"},
    {kBreadOnBoard + kButterKnife, "Spread | jam jar | Right hand | butter knife | bread",
     kRightReach + "jam jar is); it reaches Right storage, Workspace"},
    {kJamOnWorkspace + kButterKnife, "Spread | jam jar | Right hand | butter knife | bread",
     kRightReach + "bread is); it reaches Right storage, Workspace"},
    {kJamOnWorkspace + kBreadOnBoard + kKnife, "Spread | jam jar | Right hand | knife | bread", "knife must be for spread; it is for cut"},
    {kJamOnWorkspace + kBreadOnBoard + kButterKnife + "Spread | jam jar | Right hand | butter knife | bread",
     "Spread | jam jar | Right hand | butter knife | bread", "jam jar must not be empty; it is empty"},
};

}  // namespace

TEST_CASE("every motion has a passing instance and every precondition an instance breaking exactly it") {
  const MotionLibrary library = MotionLibrary::load(foonkb::test::motion_library_file());
  const std::string kitchen_file = foonkb::test::environment_file().string();
  nlohmann::json kitchen = foonkb::read_json_file(kitchen_file);
  for (const nlohmann::json& extra : nlohmann::json::parse(kExtraObjects)) kitchen["objects"].push_back(extra);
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
