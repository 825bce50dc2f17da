#include "exporters/foon_json_exporter.h"

#include <nlohmann/json.hpp>

namespace foonkb {
namespace {

using Json = nlohmann::ordered_json;

Json node_json(const UnitObject& object) {
  Json states = Json::array();
  for (const State& state : object.node.states) {
    Json entry = {{"state", state.label}, {"ingredients", state.ingredients}, {"related", state.related}};
    if (state.foon_id >= 0) entry["foon_id"] = state.foon_id;
    states.push_back(std::move(entry));
  }
  Json node = {{"label", object.node.label}, {"states", std::move(states)}};
  if (object.node.foon_id >= 0) node["foon_id"] = object.node.foon_id;
  if (object.in_motion) node["in_motion"] = true;
  if (object.category_tag) node["category_tag"] = *object.category_tag;
  return node;
}

Json side_json(const std::vector<UnitObject>& side) {
  Json nodes = Json::array();
  for (const UnitObject& object : side) nodes.push_back(node_json(object));
  return nodes;
}

}  // namespace

void write_foon_json(std::ostream& out, const Recipe& recipe) {
  Json units = Json::array();
  for (const UnitOccurrence& occurrence : recipe.units) {
    Json unit = {{"input_nodes", side_json(occurrence.unit.inputs)},
                 {"motion_node", occurrence.unit.motion},
                 {"output_nodes", side_json(occurrence.unit.outputs)}};
    if (occurrence.unit.motion_foon_id >= 0) unit["motion_foon_id"] = occurrence.unit.motion_foon_id;
    units.push_back(std::move(unit));
  }
  out << units.dump(2) << '\n';
}

}  // namespace foonkb
