#include "importers/foon_api_json.h"

#include <algorithm>
#include <initializer_list>

#include "importers/foon_time.h"
#include "importers/json_fields.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/input_text.h"

namespace foonkb {
namespace {

using nlohmann::json;
using json_fields::BadField;
using json_fields::checked_label;
using json_fields::member;

void only_keys(const json& object, const std::string& path, std::initializer_list<std::string_view> keys) {
  if (!object.is_object()) throw BadField{path, "expected an object"};
  for (const auto& [key, value] : object.items())
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string known;
      for (std::string_view k : keys) known += (known.empty() ? "" : ", ") + std::string(k);
      throw BadField{path + "/" + key, "unknown key \"" + key + "\" (expected one of " + known + ")"};
    }
}

std::string text_at(const json& object, const char* key, const std::string& path) {
  const json& value = member(object, key);
  if (!value.is_string() || normalize_label(value.get<std::string>()).empty())
    throw BadField{path + "/" + key, "expected a non-empty string"};
  return value.get<std::string>();
}

std::string label_at(const json& object, const char* key, LabelRole role, const std::string& path) {
  return checked_label(text_at(object, key, path), role, path + "/" + key);
}

// The reference writes object and state ids as numbers and motion ids as strings; both are read.
int id_at(const json& object, const char* key, const std::string& path) {
  const json& value = member(object, key);
  if (value.is_number_integer() && value.get<int64_t>() >= 0 && value.get<int64_t>() <= 1'000'000'000)
    return value.get<int>();
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    if (!text.empty() && text.size() <= 9 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::stoi(text);
  }
  throw BadField{path + "/" + key, "expected a dataset id (a number, or a string of digits)"};
}

bool in_motion_at(const json& object, const std::string& path) {
  const json& value = member(object, "object_in_motion");
  if (value.is_null()) return false;
  if (value.is_boolean()) return value.get<bool>();
  if (value.is_number_integer() && (value == 0 || value == 1)) return value == 1;
  if (value.is_string() && (value == "0" || value == "1")) return value == "1";
  throw BadField{path + "/object_in_motion", "expected \"0\" or \"1\""};
}

UnitObject object_of(const json& value, const std::string& path) {
  only_keys(value, path, {"object_id", "object_label", "object_states", "ingredients", "object_in_motion", "has_portions", "category_tag"});
  UnitObject object;
  object.node.foon_id = id_at(value, "object_id", path);
  object.node.label = label_at(value, "object_label", LabelRole::Object, path);
  object.in_motion = in_motion_at(value, path);
  const json& states = member(value, "object_states");
  if (!states.is_null() && !states.is_array()) throw BadField{path + "/object_states", "expected a list of states"};
  for (size_t i = 0; states.is_array() && i < states.size(); ++i) {
    const std::string at = path + "/object_states/" + std::to_string(i);
    only_keys(states[i], at, {"state_id", "state_label", "relative_object"});
    State state{label_at(states[i], "state_label", LabelRole::State, at)};
    state.foon_id = id_at(states[i], "state_id", at);
    if (const json& related = member(states[i], "relative_object"); !related.is_null()) {
      if (!related.is_string()) throw BadField{at + "/relative_object", "expected a string"};
      state.related = checked_label(related.get<std::string>(), LabelRole::Related, at + "/relative_object");
    }
    object.node.states.push_back(std::move(state));
  }
  const json& ingredients = member(value, "ingredients");
  if (!ingredients.is_null() && !ingredients.is_array()) throw BadField{path + "/ingredients", "expected a list of strings"};
  for (size_t i = 0; ingredients.is_array() && i < ingredients.size(); ++i) {
    if (!ingredients[i].is_string()) throw BadField{path + "/ingredients/" + std::to_string(i), "expected a string"};
    auto contains = std::find_if(object.node.states.begin(), object.node.states.end(),
                                 [](const State& state) { return normalize_label(state.label) == "contains"; });
    if (contains == object.node.states.end()) contains = object.node.states.insert(object.node.states.end(), State{"contains"});
    contains->ingredients.push_back(
        checked_label(ingredients[i].get<std::string>(), LabelRole::Ingredient, path + "/ingredients/" + std::to_string(i)));
  }
  const json& tag = member(value, "category_tag");
  if (tag.is_string() || tag.is_number_integer())
    object.category_tag = checked_label(tag.is_string() ? tag.get<std::string>() : tag.dump(), LabelRole::Object, path + "/category_tag");
  else if (!tag.is_null()) throw BadField{path + "/category_tag", "expected a string or an integer"};
  return object;
}

std::vector<UnitObject> side_of(const json& unit, const char* key, const std::string& path) {
  const json& nodes = member(unit, key);
  const std::string at = path + "/" + key;
  if (!nodes.is_array()) throw BadField{at, "expected a list of object nodes"};
  std::vector<UnitObject> objects;
  for (size_t i = 0; i < nodes.size(); ++i) objects.push_back(object_of(nodes[i], at + "/" + std::to_string(i)));
  return objects;
}

UnitOccurrence unit_of(const json& value, const std::string& path, ThreePartTimes three_part) {
  only_keys(value, path, {"input_nodes", "motion_node", "output_nodes"});
  UnitOccurrence occurrence;
  FunctionalUnit& unit = occurrence.unit;
  unit.inputs = side_of(value, "input_nodes", path);
  const json& motion = member(value, "motion_node");
  const std::string at = path + "/motion_node";
  only_keys(motion, at, {"motion_id", "motion_label", "start_time", "end_time", "robot_type", "weight_success"});
  unit.motion_foon_id = id_at(motion, "motion_id", at);
  unit.motion = label_at(motion, "motion_label", LabelRole::Motion, at);
  UnitSpan& span = occurrence.span;
  for (auto [key, raw, seconds] : {std::tuple{"start_time", &span.start_raw, &span.start_seconds},
                                   std::tuple{"end_time", &span.end_raw, &span.end_seconds}}) {
    const json& time = member(motion, key);
    if (time.is_null()) continue;
    if (!time.is_string()) throw BadField{at + "/" + key, "expected a time such as \"1:15\" or \"Assumed\""};
    *raw = time.get<std::string>();
    *seconds = parse_foon_time(*raw, three_part).seconds;
  }
  unit.outputs = side_of(value, "output_nodes", path);
  return occurrence;
}

// As in FOON text: three-part times are m:ss:hundredths when the file also writes m:ss times.
ThreePartTimes three_part_times(const json& units) {
  for (const json& unit : units)
    if (unit.is_object() && unit.contains("motion_node") && unit["motion_node"].is_object())
      for (const char* key : {"start_time", "end_time"}) {
        const json& time = member(unit["motion_node"], key);
        if (time.is_string() && is_two_part_time(time.get<std::string>())) return ThreePartTimes::Hundredths;
      }
  return ThreePartTimes::Hours;
}

}  // namespace

ReadResult parse_foon_api_json(const json& document, const std::string& file, const ReadOptions& options) {
  ReadResult result;
  try {
    only_keys(document, "", {"functional_units", "source"});
    const json& source = member(document, "source");
    if (!source.is_null()) {
      const json links = source.is_string() ? json::array({source}) : source;
      if (!links.is_array() || !std::all_of(links.begin(), links.end(), [](const json& link) { return link.is_string(); }))
        throw BadField{"/source", "expected a list of links"};
      if (!links.empty()) result.recipe.source.details_json = json{{"sources", links}}.dump();
    }
  } catch (const BadField& bad) {
    throw Error(ErrorKind::BadInput, bad.message, {file, 0, bad.path});
  }
  const json& units = document["functional_units"];
  if (!units.is_array()) throw Error(ErrorKind::BadInput, "expected a list of functional units", {file, 0, "/functional_units"});
  const ThreePartTimes three_part = three_part_times(units);
  for (size_t i = 0; i < units.size(); ++i) {
    const std::string path = "/functional_units/" + std::to_string(i);
    try {
      UnitOccurrence occurrence = unit_of(units[i], path, three_part);
      if (occurrence.unit.outputs.empty()) {
        result.skipped_units.push_back(file + ": " + path + ": unit has no output objects");
        continue;
      }
      occurrence.span.position = static_cast<int>(result.recipe.units.size());
      result.recipe.units.push_back(std::move(occurrence));
    } catch (const BadField& bad) {
      if (!options.skip_bad_units) throw Error(ErrorKind::BadInput, bad.message, {file, 0, bad.path});
      result.skipped_units.push_back(file + ": " + bad.path + ": " + bad.message);
    }
  }
  return result;
}

}  // namespace foonkb
