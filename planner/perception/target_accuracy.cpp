#include "planner/perception/target_accuracy.h"

#include <algorithm>
#include <set>

#include "src/model/text.h"

namespace foonkb::perception {

namespace {

// "scene 5: onion place frying pan" for each state of one scene's targets.
std::set<std::string> states(int scene, const std::vector<task::TargetState>& targets) {
  std::set<std::string> result;
  const std::string prefix = "scene " + std::to_string(scene) + ": ";
  for (const task::TargetState& target : targets) {
    for (const auto& [attribute, value] : target.attributes) result.insert(prefix + target.object + " " + attribute + " " + value);
    if (target.contents) {
      std::vector<std::string> contents = *target.contents;
      std::sort(contents.begin(), contents.end());
      result.insert(prefix + target.object + " contents " + join(contents, ", "));
    }
  }
  return result;
}

std::vector<task::TargetState> from_truth(const nlohmann::json& targets) {
  std::vector<task::TargetState> result;
  for (const nlohmann::json& item : targets) {
    task::TargetState target{item.at("object").get<std::string>(), {}, {}};
    for (const auto& [attribute, value] : item.items()) {
      if (attribute == "object") continue;
      if (attribute == "contents") target.contents = value.get<std::vector<std::string>>();
      else target.attributes.emplace_back(attribute, value.get<std::string>());
    }
    result.push_back(std::move(target));
  }
  return result;
}

}  // namespace

TargetAccuracy target_accuracy(const nlohmann::json& expected_targets, const task::Targets& estimated) {
  TargetAccuracy accuracy;
  for (const nlohmann::json& scene : expected_targets) {
    const int index = scene.at("scene").get<int>();
    const std::set<std::string> expected = states(index, from_truth(scene.at("targets")));
    std::set<std::string> estimate;
    if (index >= 1 && static_cast<size_t>(index) <= estimated.scenes.size())
      estimate = states(index, estimated.scenes[static_cast<size_t>(index) - 1].targets);
    accuracy.expected += expected.size();
    for (const std::string& state : expected) {
      if (estimate.count(state)) ++accuracy.found;
      else accuracy.missed.push_back(state);
    }
    for (const std::string& state : estimate) accuracy.extra += expected.count(state) ? 0 : 1;
  }
  return accuracy;
}

}  // namespace foonkb::perception
