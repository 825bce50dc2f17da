#include "importers/foon_json.h"

#include <nlohmann/json.hpp>

#include "importers/foon_api_json.h"
#include "importers/recipe_reader.h"
#include "importers/json_fields.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/input_file.h"
#include "src/model/input_text.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

using nlohmann::json;
using json_fields::BadField;
using json_fields::checked_label;
using json_fields::member;

std::string text_of(const json& value, const std::string& path, bool required) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null() && !required) return {};
  throw BadField{path, required ? "expected a string" : "expected a string or null"};
}

std::string label_of(const json& value, LabelRole role, const std::string& path, bool required) {
  return checked_label(text_of(value, path, required), role, path);
}

std::vector<std::string> labels_of(const json& value, LabelRole role, const std::string& path) {
  std::vector<std::string> texts;
  if (value.is_null()) return texts;
  if (!value.is_array()) throw BadField{path, "expected a list of strings"};
  for (size_t i = 0; i < value.size(); ++i) texts.push_back(label_of(value[i], role, path + "/" + std::to_string(i), true));
  return texts;
}

// A dataset id ("foon_id", "motion_foon_id"): -1 when absent.
int foon_id_of(const json& value, const std::string& path) {
  if (value.is_null()) return -1;
  if (!value.is_number_integer() || value.get<int64_t>() < 0 || value.get<int64_t>() > 1'000'000'000)
    throw BadField{path, "expected a dataset id (a number from 0)"};
  return value.get<int>();
}

State& state_named(ObjectNode& node, const std::string& label) {
  for (State& state : node.states)
    if (normalize_label(state.label) == label) return state;
  return node.states.emplace_back(State{label});
}

UnitObject node_of(const json& value, const std::string& path) {
  if (!value.is_object()) throw BadField{path, "expected an object node {\"label\", \"states\", ...}"};
  UnitObject object;
  object.node.label = label_of(member(value, "label"), LabelRole::Object, path + "/label", true);
  object.node.foon_id = foon_id_of(member(value, "foon_id"), path + "/foon_id");
  const json& states = member(value, "states");
  if (!states.is_null() && !states.is_array()) throw BadField{path + "/states", "expected a list of states"};
  bool lossless = false;
  for (size_t i = 0; states.is_array() && i < states.size(); ++i) {
    const std::string at = path + "/states/" + std::to_string(i);
    const json& state = states[i];
    if (state.is_string()) {
      object.node.states.push_back(State{checked_label(state.get<std::string>(), LabelRole::State, at)});
    } else if (state.is_object()) {
      lossless = true;
      object.node.states.push_back(State{label_of(member(state, "state"), LabelRole::State, at + "/state", true),
                                         labels_of(member(state, "ingredients"), LabelRole::Ingredient, at + "/ingredients"),
                                         label_of(member(state, "related"), LabelRole::Related, at + "/related", false),
                                         foon_id_of(member(state, "foon_id"), at + "/foon_id")});
      if (!trim(object.node.states.back().related).empty() && normalize_label(object.node.states.back().label) == "contains")
        throw BadField{at + "/related", "a 'contains' state has ingredients, not a related object (FOON text reads [...] after 'contains' as ingredients)"};
    } else {
      throw BadField{at, "expected a state: a string or {\"state\", \"ingredients\", \"related\"}"};
    }
  }
  if (!lossless) {
    std::vector<std::string> ingredients = labels_of(member(value, "ingredients"), LabelRole::Ingredient, path + "/ingredients");
    if (!ingredients.empty()) {
      auto& list = state_named(object.node, "contains").ingredients;
      list.insert(list.end(), ingredients.begin(), ingredients.end());
    }
    std::string container = label_of(member(value, "container"), LabelRole::Related, path + "/container", false);
    if (!normalize_label(container).empty()) state_named(object.node, "in").related = container;
  }
  const json& in_motion = member(value, "in_motion");
  if (!in_motion.is_null() && !in_motion.is_boolean()) throw BadField{path + "/in_motion", "expected true or false"};
  object.in_motion = in_motion.is_boolean() && in_motion.get<bool>();
  const json& tag = member(value, "category_tag");
  if (tag.is_string() || tag.is_number_integer())
    object.category_tag = checked_label(tag.is_string() ? tag.get<std::string>() : tag.dump(), LabelRole::Object, path + "/category_tag");
  else if (!tag.is_null()) throw BadField{path + "/category_tag", "expected a string or an integer"};
  return object;
}

std::vector<UnitObject> nodes_of(const json& unit, const char* key, const std::string& path) {
  const json& nodes = member(unit, key);
  const std::string at = path + "/" + key;
  if (!nodes.is_array()) throw BadField{at, "expected a list of object nodes"};
  std::vector<UnitObject> objects;
  for (size_t i = 0; i < nodes.size(); ++i) objects.push_back(node_of(nodes[i], at + "/" + std::to_string(i)));
  return objects;
}

FunctionalUnit unit_of(const json& value, const std::string& path) {
  if (!value.is_object()) throw BadField{path, "expected a unit {\"input_nodes\", \"motion_node\", \"output_nodes\"}"};
  FunctionalUnit unit;
  unit.inputs = nodes_of(value, "input_nodes", path);
  unit.motion = label_of(member(value, "motion_node"), LabelRole::Motion, path + "/motion_node", true);
  unit.motion_foon_id = foon_id_of(member(value, "motion_foon_id"), path + "/motion_foon_id");
  unit.outputs = nodes_of(value, "output_nodes", path);
  return unit;
}

}  // namespace

ReadResult parse_foon_json(std::string_view bytes, const std::string& file, const ReadOptions& options) {
  json document = parse_json(bytes, file);
  if (document.is_object() && document.contains("functional_units")) return parse_foon_api_json(document, file, options);
  std::string root;
  if (document.is_object() && document.contains("units")) {
    document = document["units"];
    root = "/units";
  }
  if (!document.is_array())
    throw Error(ErrorKind::BadInput, "expected a list of functional units", {file, 0, root.empty() ? "/" : root});
  ReadResult result;
  for (size_t i = 0; i < document.size(); ++i) {
    const std::string path = root + "/" + std::to_string(i);
    try {
      FunctionalUnit unit = unit_of(document[i], path);
      if (unit.outputs.empty()) {
        result.skipped_units.push_back(file + ": " + path + ": unit has no output objects");
        continue;
      }
      UnitSpan span;
      span.position = static_cast<int>(result.recipe.units.size());
      result.recipe.units.push_back(UnitOccurrence{std::move(unit), span});
    } catch (const BadField& bad) {
      if (!options.skip_bad_units) throw Error(ErrorKind::BadInput, bad.message, {file, 0, bad.path});
      result.skipped_units.push_back(file + ": " + bad.path + ": " + bad.message);
    }
  }
  return result;
}

ReadResult read_foon_json(const std::filesystem::path& path, const ReadOptions& options) {
  return read_recipe_with(parse_foon_json, "foon-json", path, options);
}

}  // namespace foonkb
