#include "src/graph/available_objects.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "src/graph/state_syntax.h"
#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/identity.h"

namespace foonkb {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const Location& where, const std::string& message) {
  throw Error(ErrorKind::BadInput, message, where);
}

Location at(const std::filesystem::path& file, const std::string& pointer) {
  return Location{.file = file.string(), .field = pointer};
}

std::string string_at(const json& value, const std::filesystem::path& file, const std::string& pointer) {
  if (!value.is_string()) bad(at(file, pointer), "expected a string");
  return value.get<std::string>();
}

State state_from_json(const json& value, const std::filesystem::path& file, const std::string& pointer) {
  if (value.is_string()) return parse_state(value.get<std::string>(), at(file, pointer));
  if (!value.is_object() || !value.contains("state"))
    bad(at(file, pointer), "expected a state: a string such as \"on[plate]\" or an object with \"state\"");
  refuse_unknown_keys(value, {"state", "ingredients", "related"}, file.string(), pointer);
  State state{string_at(value["state"], file, pointer + "/state")};
  if (value.contains("ingredients")) {
    const json& ingredients = value["ingredients"];
    if (!ingredients.is_array()) bad(at(file, pointer + "/ingredients"), "expected a list of strings");
    for (size_t i = 0; i < ingredients.size(); ++i)
      state.ingredients.push_back(string_at(ingredients[i], file, pointer + "/ingredients/" + std::to_string(i)));
  }
  if (value.contains("related")) state.related = string_at(value["related"], file, pointer + "/related");
  return state;
}

ObjectNode object_from_json(const json& value, const std::filesystem::path& file, const std::string& pointer) {
  if (!value.is_object() || !value.contains("label"))
    bad(at(file, pointer), "expected an object node with \"label\" and \"states\"");
  refuse_unknown_keys(value, {"label", "states"}, file.string(), pointer);
  ObjectNode node{string_at(value["label"], file, pointer + "/label")};
  if (node.label.find_first_not_of(" \t") == std::string::npos) bad(at(file, pointer + "/label"), "empty label");
  if (value.contains("states")) {
    const json& states = value["states"];
    if (!states.is_array()) bad(at(file, pointer + "/states"), "expected a list of states");
    for (size_t i = 0; i < states.size(); ++i)
      node.states.push_back(state_from_json(states[i], file, pointer + "/states/" + std::to_string(i)));
  }
  canonicalize(node);
  return node;
}

}  // namespace

std::vector<ObjectNode> read_kitchen_file(const std::filesystem::path& path) {
  json document = read_json_file(path, "kitchen file");
  const json* objects = &document;
  std::string prefix;
  if (document.is_object()) {
    if (!document.contains("objects")) bad(at(path, ""), "expected {\"objects\": [...]} or a list of objects");
    refuse_unknown_keys(document, {"objects", "description"}, path.string(), "");
    objects = &document["objects"];
    prefix = "/objects";
  }
  if (!objects->is_array()) bad(at(path, prefix), "expected a list of object nodes");
  std::vector<ObjectNode> items;
  for (size_t i = 0; i < objects->size(); ++i)
    items.push_back(object_from_json((*objects)[i], path, prefix + "/" + std::to_string(i)));
  return items;
}

AvailableObjects::AvailableObjects(const UniverseGraph& graph, const std::vector<ObjectNode>& items) : AvailableObjects(graph.object_count()) {
  for (const ObjectNode& item : items) {
    const std::string key = object_key(item);
    bool known = false;
    for (uint32_t object : graph.objects_labelled(item.label)) {
      if (object_key(graph.universe().objects[object]) != key) continue;
      add(object);
      known = true;
      break;
    }
    if (!known) unknown_.push_back(item);
  }
  std::sort(objects_.begin(), objects_.end());
}

AvailableObjects AvailableObjects::recipe_starts(const UniverseGraph& graph) {
  const Universe& universe = graph.universe();
  AvailableObjects kitchen(graph.object_count());
  std::vector<char> made(graph.object_count(), 0);
  std::vector<size_t> made_here;  // to reset `made` per recipe in time proportional to the recipe
  for (const UniverseRecipe& recipe : universe.recipes) {
    for (size_t unit : recipe.units) {
      for (const UnitEdge& input : universe.units[unit].inputs)
        if (!made[input.object]) kitchen.add(input.object);
      for (const UnitEdge& output : universe.units[unit].outputs) {
        if (!made[output.object]) made_here.push_back(output.object);
        made[output.object] = 1;
      }
    }
    for (size_t object : made_here) made[object] = 0;
    made_here.clear();
  }
  std::sort(kitchen.objects_.begin(), kitchen.objects_.end());
  return kitchen;
}

void AvailableObjects::add(size_t object) {
  if (available_[object]) return;
  available_[object] = 1;
  objects_.push_back(object);
}

}  // namespace foonkb
