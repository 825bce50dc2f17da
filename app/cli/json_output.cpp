#include "app/cli/json_output.h"

#include <iostream>

#include "src/graph/state_syntax.h"

namespace foonkb::cli {
namespace {

// A shell word: as it is when it holds only characters no shell treats specially, else single-quoted.
std::string shell_word(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.,:/+@%") == std::string::npos;
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

Json object_json(const ObjectNode& node) {
  Json states = Json::array();
  for (const State& state : node.states) states.push_back(state_text(state));
  return {{"label", node.label}, {"states", std::move(states)}};
}

Json unit_json(const FunctionalUnit& unit) {
  auto side = [](const std::vector<UnitObject>& objects) {
    Json nodes = Json::array();
    for (const UnitObject& object : objects) {
      Json node = object_json(object.node);
      node["in_motion"] = object.in_motion;
      if (object.category_tag) node["category_tag"] = *object.category_tag;
      nodes.push_back(std::move(node));
    }
    return nodes;
  };
  return {{"motion", unit.motion}, {"inputs", side(unit.inputs)}, {"outputs", side(unit.outputs)}};
}

std::string goal_arguments(const ObjectNode& goal) {
  std::string text = "--goal " + shell_word(goal.label);
  for (const State& state : goal.states) text += " --state " + shell_word(state_text(state));
  return text;
}

void print_json(const Json& document) { std::cout << document.dump(2) << "\n"; }

}  // namespace foonkb::cli
