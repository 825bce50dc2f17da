#include "tests/support/universes.h"

#include <stdexcept>

#include "src/graph/state_syntax.h"
#include "src/model/identity.h"

namespace foonkb::test {

ObjectNode object(const std::string& text) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    size_t bar = text.find('|', start);
    parts.push_back(text.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  ObjectNode node{normalize_label(parts[0])};
  for (size_t i = 1; i < parts.size(); ++i) node.states.push_back(parse_state(parts[i]));
  canonicalize(node);
  return node;
}

std::vector<UnitObject> side(const std::vector<std::string>& texts) {
  std::vector<UnitObject> objects;
  for (const std::string& text : texts) {
    const bool moving = !text.empty() && text[0] == '*';
    objects.push_back({object(moving ? text.substr(1) : text), moving});
  }
  return objects;
}

UnitOccurrence unit(const std::string& motion, const std::vector<std::string>& inputs,
                    const std::vector<std::string>& outputs) {
  return {FunctionalUnit{side(inputs), motion, side(outputs)}};
}

Recipe recipe(const std::string& name, std::vector<UnitOccurrence> units) {
  Recipe result{Source{.kind = "test", .name = name}, std::move(units)};
  for (size_t i = 0; i < result.units.size(); ++i) result.units[i].span.position = static_cast<int>(i);
  return result;
}

std::vector<std::string> unit_keys(const Recipe& recipe) {
  std::vector<std::string> keys;
  for (const UnitOccurrence& occurrence : recipe.units) {
    FunctionalUnit unit = occurrence.unit;
    canonicalize(unit);
    keys.push_back(unit_key(unit));
  }
  return keys;
}

size_t index_of(const Universe& universe, const std::string& text) {
  const std::string key = object_key(object(text));
  for (size_t i = 0; i < universe.objects.size(); ++i)
    if (object_key(universe.objects[i]) == key) return i;
  throw std::runtime_error("no object " + text);
}

bool executable(const Universe& universe, const std::vector<size_t>& kitchen, const TaskTree& tree) {
  std::set<size_t> available(kitchen.begin(), kitchen.end());
  for (size_t unit : tree.units) {
    for (const UnitEdge& input : universe.units[unit].inputs)
      if (!available.count(input.object)) return false;
    for (const UnitEdge& output : universe.units[unit].outputs) available.insert(output.object);
  }
  return available.count(tree.goal) > 0;
}

std::set<size_t> distinct(const std::vector<size_t>& units) { return {units.begin(), units.end()}; }

UniverseKeys universe_keys(const Universe& universe) {
  UniverseKeys keys;
  for (const ObjectNode& node : universe.objects) keys.objects.insert(object_key(node));
  for (const UniverseUnit& stored : universe.units) {
    FunctionalUnit unit;
    unit.motion = stored.motion;
    for (const UnitEdge& edge : stored.inputs) unit.inputs.push_back({universe.objects[edge.object], edge.in_motion});
    for (const UnitEdge& edge : stored.outputs) unit.outputs.push_back({universe.objects[edge.object], edge.in_motion});
    keys.units.insert(unit_key(unit));
  }
  return keys;
}

}  // namespace foonkb::test
