#include "exporters/foon_api_json_exporter.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "exporters/foon_ids.h"

namespace foonkb {
namespace {

using Json = nlohmann::ordered_json;

Json object_json(const UnitObject& object, FoonIds& ids) {
  Json states = Json::array();
  std::vector<std::string> ingredients;
  for (const State& state : object.node.states) {
    Json entry = {{"state_id", ids.state(state)}, {"state_label", state.label}};
    if (!state.related.empty()) entry["relative_object"] = state.related;
    states.push_back(std::move(entry));
    for (const std::string& ingredient : state.ingredients)
      if (std::find(ingredients.begin(), ingredients.end(), ingredient) == ingredients.end()) ingredients.push_back(ingredient);
  }
  Json node = {{"object_id", ids.object(object.node)},
               {"object_label", object.node.label},
               {"object_states", std::move(states)},
               {"ingredients", ingredients},
               {"object_in_motion", object.in_motion ? "1" : "0"},
               {"has_portions", "False"}};
  if (object.category_tag) node["category_tag"] = *object.category_tag;
  return node;
}

Json side_json(const std::vector<UnitObject>& side, FoonIds& ids) {
  Json nodes = Json::array();
  for (const UnitObject& object : side) nodes.push_back(object_json(object, ids));
  return nodes;
}

}  // namespace

void write_foon_api_json(std::ostream& out, const Recipe& recipe, const NextFoonIds& next) {
  FoonIds ids(recipe, next);
  Json units = Json::array();
  for (const UnitOccurrence& occurrence : recipe.units) {
    const FunctionalUnit& unit = occurrence.unit;
    Json inputs = side_json(unit.inputs, ids);
    Json motion = {{"motion_id", std::to_string(ids.motion(unit))},
                   {"motion_label", unit.motion},
                   {"start_time", foon_time(occurrence.span.start_raw)},
                   {"end_time", foon_time(occurrence.span.end_raw)}};
    units.push_back({{"input_nodes", std::move(inputs)}, {"motion_node", std::move(motion)}, {"output_nodes", side_json(unit.outputs, ids)}});
  }
  Json document = {{"functional_units", std::move(units)}};
  if (const std::vector<std::string> links = source_links(recipe.source); !links.empty()) document["source"] = links;
  out << document.dump(2) << '\n';
}

}  // namespace foonkb
