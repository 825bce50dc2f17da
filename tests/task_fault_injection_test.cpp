// Error injection: each recipe's planned (correct) plan gets one seeded fault; an oracle written
// here from the rules of the motions this kitchen can use (data/motion_library.json's descriptions), independent of the library compiler and the validator, says
// whether and where the faulted plan breaks; the validator must agree on every trial.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "planner/task/json_input.h"
#include "planner/task/offline_planner.h"
#include "planner/task/validator.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"

using namespace foonkb;
using namespace foonkb::task;

namespace {


// The kitchen as plain strings, read straight from the environment file.
struct OracleKitchen {
  std::map<std::string, std::string> kind, use, place, status, power, lid;
  std::map<std::string, std::set<std::string>> reached;  // per hand: the regions it works in

  explicit OracleKitchen(const std::string& file) {
    const nlohmann::json document = read_json_file(file);
    std::set<std::string> regions;
    for (const auto& region : document["regions"]) {
      kind[region["name"]] = "region";
      regions.insert(region["name"].get<std::string>());
    }
    for (const auto& hand : document["hands"]) {
      kind[hand["name"]] = "hand";
      reached[hand["name"]] = hand.contains("reaches") ? hand["reaches"].get<std::set<std::string>>() : regions;
    }
    for (const auto& object : document["objects"]) {
      const std::string name = object["name"];
      kind[name] = object["type"];
      use[name] = object.value("use", "");
      place[name] = object["place"];
      status[name] = object.value("status", "none");
      const nlohmann::json attributes = object.value("attributes", nlohmann::json::object());
      power[name] = attributes.value("power", "off");
      lid[name] = attributes.value("lid", "none");
    }
  }
  bool is(const std::string& name, std::initializer_list<const char*> kinds) const {
    auto found = kind.find(name);
    return found != kind.end() && std::any_of(kinds.begin(), kinds.end(), [&](const char* k) { return found->second == k; });
  }
  bool holds(const std::string& hand, const std::string& object) const {
    auto found = place.find(object);
    return found != place.end() && found->second == hand;
  }
  bool empty_hand(const std::string& hand) const {
    return std::none_of(place.begin(), place.end(), [&](const auto& item) { return item.second == hand; });
  }
  bool has_contents(const std::string& container) const { return !empty_hand(container); }
  // Cut only in one piece: as it came, whole, raw or peeled.
  static bool in_one_piece(const std::string& status) {
    return status == "none" || status == "whole" || status == "raw" || status == "peeled";
  }
  // The hand reaches the region the thing stands in (up through containers and machines).
  bool reaches(const std::string& hand, std::string thing) const {
    for (size_t depth = 0; place.count(thing) && depth <= place.size(); ++depth) thing = place.at(thing);
    return is(thing, {"region"}) && reached.at(hand).count(thing) > 0;
  }
  void for_contents(const std::string& container, auto&& change) {
    for (auto& [object, where] : place)
      if (where == container) change(object);
  }

  // Applies one step when every rule of its motion holds; false (state unchanged) otherwise.
  bool step(const PlanStep& step) {
    auto arg = [&](const char* name) {
      const std::string* value = step.argument(name);
      return value ? *value : std::string();
    };
    const std::string object = arg("object"), hand = arg("hand");
    if (!is(hand, {"hand"})) return false;
    if (step.motion == "Pick" || step.motion == "Place") {
      const std::string location = arg("location");
      if (!is(object, {"ingredient", "container", "tool"}) || !is(location, {"region", "container", "machine"}) ||
          object == location || !reaches(hand, location))
        return false;
      if (step.motion == "Pick") {
        if (!empty_hand(hand) || place[object] != location || (status[object] != "none" && status[object] != "whole")) return false;
        place[object] = hand;
      } else {
        if (!holds(hand, object)) return false;
        place[object] = location;
      }
      return true;
    }
    if (step.motion == "Pour") {
      const std::string to = arg("to");
      if (!is(object, {"container"}) || !is(to, {"container"}) || object == to || !holds(hand, object) ||
          !has_contents(object) || !reaches(hand, to))
        return false;
      for_contents(object, [&](const std::string& inside) { place[inside] = to; });
      return true;
    }
    // Switches and lids: the empty hand at a machine (or a container's lid).
    if (step.motion == "Turn on" || step.motion == "Turn off" || step.motion == "Open" || step.motion == "Close") {
      const bool switches = step.motion == "Turn on" || step.motion == "Turn off";
      if (!is(object, switches ? std::initializer_list<const char*>{"machine"} : std::initializer_list<const char*>{"container", "machine"}) ||
          !empty_hand(hand) || !reaches(hand, object))
        return false;
      if (step.motion == "Turn on" && power[object] == "on") return false;
      if (step.motion == "Turn off" && power[object] != "on") return false;
      if (step.motion == "Open" && lid[object] != "closed") return false;
      if (step.motion == "Close" && lid[object] == "closed") return false;
      if (switches) power[object] = step.motion == "Turn on" ? "on" : "off";
      else lid[object] = step.motion == "Open" ? "open" : "closed";
      return true;
    }
    if (step.motion == "Crack") {
      const std::string to = arg("to");
      if (!is(object, {"ingredient"}) || !is(to, {"container"}) || !holds(hand, object) || !reaches(hand, to) ||
          (status[object] != "whole" && status[object] != "raw"))
        return false;
      place[object] = to;
      status[object] = "cracked";
      return true;
    }
    const std::string tool = arg("tool");
    if (!is(tool, {"tool"}) || !holds(hand, tool) || object == tool) return false;
    if (step.motion == "Cut") {
      const std::string board = arg("location");
      if (!is(object, {"ingredient"}) || !is(board, {"container"}) || use[tool] != "cut" || use[board] != "cut on" ||
          place[object] != board || !in_one_piece(status[object]) || !reaches(hand, board))
        return false;
      status[object] = "cut";
      return true;
    }
    if (!is(object, {"container"}) || !has_contents(object)) return false;
    if (step.motion == "Mix") {
      if (use[tool] != "mix" || use[object] != "mix in" || !reaches(hand, object)) return false;
      for_contents(object, [&](const std::string& inside) { status[inside] = "mixed"; });
      return true;
    }
    if (step.motion == "Stir") {
      if (use[tool] != "stir" || !reaches(hand, object)) return false;
      for_contents(object, [&](const std::string& inside) { status[inside] = "mixed"; });
      return true;
    }
    if (step.motion == "Cook") {
      const std::string machine = arg("machine");
      if (!is(machine, {"machine"}) || use[tool] != "stir" || place[object] != machine || !reaches(hand, machine)) return false;
      for_contents(object, [&](const std::string& inside) { status[inside] = "cooked"; });
      return true;
    }
    return false;
  }
};

// The first step the oracle rejects, or nothing when the whole plan holds.
std::optional<size_t> oracle_first_failure(const std::string& environment, const Plan& plan) {
  OracleKitchen kitchen(environment);
  for (size_t s = 0; s < plan.steps.size(); ++s)
    if (!kitchen.step(plan.steps[s])) return s;
  return std::nullopt;
}

void set_argument(PlanStep& step, const std::string& name, const std::string& value) {
  for (auto& argument : step.arguments)
    if (argument.first == name) argument.second = value;
}

enum class Fault { DropStep, SwapHands, WrongLocation, UnknownObject, SwapSteps };
constexpr Fault kFaults[] = {Fault::DropStep, Fault::SwapHands, Fault::WrongLocation, Fault::UnknownObject, Fault::SwapSteps};

Plan inject(Plan plan, Fault fault, std::mt19937& random, const std::vector<std::string>& places) {
  auto pick = [&](size_t count) { return static_cast<size_t>(random() % count); };
  const size_t at = pick(plan.steps.size());
  PlanStep& step = plan.steps[at];
  switch (fault) {
    case Fault::DropStep: plan.steps.erase(plan.steps.begin() + static_cast<long>(at)); break;
    case Fault::SwapHands:
      set_argument(step, "hand", *step.argument("hand") == "Left hand" ? "Right hand" : "Left hand");
      break;
    case Fault::WrongLocation: {
      // The location, the destination or the machine of the step, whichever it has.
      for (const char* name : {"location", "to", "machine"})
        if (const std::string* now = step.argument(name)) {
          std::string other;
          do other = places[pick(places.size())];
          while (other == *now);
          set_argument(step, name, other);
          break;
        }
      break;
    }
    case Fault::UnknownObject: set_argument(step, "object", "saffron"); break;
    case Fault::SwapSteps: {
      size_t other = pick(plan.steps.size() - 1);
      if (other >= at) ++other;
      std::swap(plan.steps[at], plan.steps[other]);
      break;
    }
  }
  return plan;
}

}  // namespace

TEST_CASE("the oracle accepts every planned plan, so it can judge the faulted ones") {
  const test::SampleKitchen kitchen;
  const std::string kitchen_file = test::environment_file().string();
  for (const char* recipe : {"gyudon", "beef_stir_fry", "onion_salad", "scrambled_egg", "tomato_salad"}) {
    INFO(recipe);
    const Targets targets = kitchen.recipe(recipe);
    const PlanResult result = OfflinePlanner(kitchen.world, targets).plan();
    REQUIRE(result.solved());
    REQUIRE_FALSE(result.plan.steps.empty());
    CHECK_FALSE(oracle_first_failure(kitchen_file, result.plan).has_value());
  }
}

TEST_CASE("1250 seeded faults: the validator rejects every one that breaks a precondition, at the first broken step") {
  const test::SampleKitchen kitchen;
  const MotionLibrary& library = kitchen.library;
  const Environment& environment = kitchen.environment;
  const World& world = kitchen.world;
  const Validator& validator = kitchen.validator;
  const std::string kitchen_file = test::environment_file().string();
  std::vector<std::string> places;
  for (const Region& region : environment.regions) places.push_back(region.name);
  for (const EnvironmentObject& object : environment.objects)
    if (object.holds_things()) places.push_back(object.name);

  std::mt19937 random(20240611);
  size_t trials = 0, breaking = 0, rejected_at_first = 0, harmless_accepted = 0;
  std::map<Fault, size_t> breaking_by_fault;
  for (const char* recipe : {"gyudon", "beef_stir_fry", "onion_salad", "scrambled_egg", "tomato_salad"}) {
    const Targets targets = kitchen.recipe(recipe);
    const Plan correct = OfflinePlanner(world, targets).plan().plan;
    REQUIRE(correct.steps.size() >= 2);
    for (Fault fault : kFaults)
      for (int trial = 0; trial < 50; ++trial) {
        const Plan faulted = inject(correct, fault, random, places);
        const std::optional<size_t> broken = oracle_first_failure(kitchen_file, faulted);
        const ValidationResult verdict = validator.validate(faulted);
        ++trials;
        if (broken) {
          ++breaking;
          ++breaking_by_fault[fault];
          INFO(recipe << " fault " << static_cast<int>(fault) << " trial " << trial << "\n" << plan_to_text(faulted, library));
          REQUIRE_FALSE(verdict.ok());
          CHECK(verdict.failure->step == *broken);
          if (verdict.failure->step == *broken) ++rejected_at_first;
          if (fault == Fault::UnknownObject && verdict.failure->step == *broken)
            CHECK(verdict.failure->kind == FailureKind::UnknownName);
        } else {
          // A fault that breaks nothing (two independent steps swapped) must not be rejected either.
          INFO(recipe << " harmless fault " << static_cast<int>(fault) << "\n" << plan_to_text(faulted, library));
          CHECK(verdict.ok());
          if (verdict.ok()) ++harmless_accepted;
        }
      }
  }
  CHECK(trials == 1250);
  CHECK(rejected_at_first == breaking);
  CHECK(breaking + harmless_accepted == trials);
  // Every kind of fault breaks plans often enough to be exercised.
  for (Fault fault : kFaults) CHECK(breaking_by_fault[fault] >= 25);
  WARN("faults that break a precondition: " << breaking << " of " << trials << ", all rejected at the first broken step");
}
