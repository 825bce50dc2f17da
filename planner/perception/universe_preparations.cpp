#include "planner/perception/universe_preparations.h"

#include <algorithm>
#include <set>

namespace foonkb::perception {

namespace {

// The place a node's states ground to ("in [frying pan]" -> frying pan), "" when none.
std::string place_of(const ObjectNode& node, const task::GroundingMap& grounding) {
  for (const State& state : node.states) {
    const auto grounded = grounding.ground_state(state);
    if (grounded && grounded->attribute == "place" && !grounded->values.empty()) return grounded->values.front();
  }
  return "";
}

std::string status_of(const ObjectNode& node, const task::GroundingMap& grounding) {
  for (const State& state : node.states) {
    const auto grounded = grounding.ground_state(state);
    if (grounded && grounded->attribute == "status" && !grounded->values.empty()) return grounded->values.front();
  }
  return "";
}

}  // namespace

UniversePreparations::UniversePreparations(const Universe& universe, const task::GroundingMap& grounding)
    : grounding_(grounding) {
  for (const UniverseUnit& unit : universe.units) {
    for (const UnitEdge& output : unit.outputs) {
      const ObjectNode& after = universe.objects[output.object];
      const std::string place = place_of(after, grounding);
      if (place.empty()) continue;
      for (const UnitEdge& input : unit.inputs) {
        const ObjectNode& before = universe.objects[input.object];
        if (before.label != after.label || place_of(before, grounding) == place) continue;
        const std::string status = status_of(before, grounding);
        if (status.empty()) continue;
        const Key key{grounding.canonical_object(before.label), place};
        ++units_[key];
        ++statuses_[key][status];
      }
    }
  }
}

std::string UniversePreparations::status_going_in(std::string_view label, std::string_view container) const {
  const Key key{grounding_.canonical_object(label), grounding_.canonical_object(container)};
  const auto total = units_.find(key);
  if (total == units_.end()) return "";
  for (const auto& [status, count] : statuses_.at(key))
    if (2 * count > total->second) return status;
  return "";
}

task::Targets with_preparations(const task::Targets& targets, const UniversePreparations& preparations,
                                const task::Environment& environment, const task::MotionLibrary& library) {
  const task::AttributeSpec* statuses = library.find_attribute("status");
  const auto declared = [&](const std::string& value) {
    return statuses && std::find(statuses->values.begin(), statuses->values.end(), value) != statuses->values.end();
  };
  task::Targets completed = targets;
  std::set<std::string> has_status;  // ingredients a scene gave a status so far
  for (task::TargetScene& scene : completed.scenes) {
    for (task::TargetState& target : scene.targets) {
      const task::EnvironmentObject* object = environment.find_object(target.object);
      if (!object || object->kind != task::EntityKind::Ingredient) continue;
      const auto attribute = [&](const std::string& name) {
        return std::find_if(target.attributes.begin(), target.attributes.end(), [&](const auto& a) { return a.first == name; });
      };
      if (attribute("status") != target.attributes.end()) {
        has_status.insert(target.object);
        continue;
      }
      const auto place = attribute("place");
      if (place == target.attributes.end() || has_status.count(target.object)) continue;
      const task::EnvironmentObject* holder = environment.find_object(place->second);
      if (!holder || holder->kind != task::EntityKind::Container) continue;
      const std::string status = preparations.status_going_in(target.object, holder->name);
      if (status.empty() || !declared(status) || status == task::Environment::attribute(*object, "status")) continue;
      target.attributes.emplace_back("status", status);
      has_status.insert(target.object);
    }
  }
  return completed;
}

}  // namespace foonkb::perception
