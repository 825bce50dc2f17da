#include "exporters/foon_ids.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace foonkb {

void FoonIds::Vocabulary::learn(const std::string& label, int id) {
  if (id < 0) return;
  by_label_.emplace(label, id);
  next_ = std::max(next_, id + 1);
}

int FoonIds::Vocabulary::of(const std::string& label, int id) {
  if (id >= 0) return id;
  auto [found, inserted] = by_label_.emplace(label, next_);
  if (inserted) ++next_;
  return found->second;
}

FoonIds::FoonIds(const Recipe& recipe, const NextFoonIds& next)
    : objects_(next.object), states_(next.state), motions_(next.motion) {
  auto learn = [&](const UnitObject& object) {
    objects_.learn(object.node.label, object.node.foon_id);
    for (const State& state : object.node.states) states_.learn(state.label, state.foon_id);
  };
  for (const UnitOccurrence& occurrence : recipe.units) {
    for (const UnitObject& object : occurrence.unit.inputs) learn(object);
    for (const UnitObject& object : occurrence.unit.outputs) learn(object);
    motions_.learn(occurrence.unit.motion, occurrence.unit.motion_foon_id);
  }
}

std::vector<std::string> source_links(const Source& source) {
  std::vector<std::string> links;
  if (source.details_json.empty()) return links;
  const nlohmann::json details = nlohmann::json::parse(source.details_json, nullptr, false);
  if (!details.is_object()) return links;
  auto found = details.find("sources");
  if (found == details.end() || !found->is_array()) return links;
  for (const auto& link : *found)
    if (link.is_string()) links.push_back(link.get<std::string>());
  return links;
}

}  // namespace foonkb
