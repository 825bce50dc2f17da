#include "planner/task/environment.h"

#include <map>

#include "planner/task/json_input.h"
#include "planner/task/motion_library.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/text.h"

namespace foonkb::task {
namespace {

using nlohmann::json;

Vector3 vector3(const json& value) { return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()}; }

json to_json(const Vector3& value) { return json::array({value[0], value[1], value[2]}); }

template <typename Item>
const Item* find_named(const std::vector<Item>& items, std::string_view name) {
  const std::string wanted = normalize_label(name);
  for (const Item& item : items)
    if (normalize_label(item.name) == wanted) return &item;
  return nullptr;
}

EntityKind object_kind(const std::string& type, const std::string& file, const std::string& path) {
  const std::optional<EntityKind> kind = parse_object_kind(type);
  if (!kind) fail(file, path, "type '" + type + "' is not ingredient, container, tool or machine");
  return *kind;
}

}  // namespace

std::optional<EntityKind> parse_object_kind(std::string_view type) {
  for (EntityKind kind : {EntityKind::Ingredient, EntityKind::Container, EntityKind::Tool, EntityKind::Machine})
    if (kind_name(kind) == type) return kind;
  return std::nullopt;
}

void EnvironmentObject::move_to(const std::string& new_place) {
  if (normalize_label(new_place) == normalize_label(place)) return;
  place = new_place;
  position.reset();
  reached_by.reset();
}

std::string Environment::attribute(const EnvironmentObject& object, std::string_view name) {
  for (const auto& [key, value] : object.attributes)
    if (key == name) return value;
  return "";
}

const EnvironmentObject* Environment::find_object(std::string_view name) const { return find_named(objects, name); }
const Region* Environment::find_region(std::string_view name) const { return find_named(regions, name); }
const Hand* Environment::find_hand(std::string_view name) const { return find_named(hands, name); }

Environment Environment::load(const std::filesystem::path& file, const MotionLibrary& library) {
  return parse(read_json_file(file, "environment file"), file.string(), library);
}

std::vector<std::string> Environment::inferred_forms() const {
  std::vector<std::string> result;
  for (const EnvironmentObject& object : objects)
    if (object.form_inferred) result.push_back(object.name + " (" + std::string(form_name(object.form)) + ")");
  return result;
}

Environment Environment::parse(const json& document, const std::string& file, const MotionLibrary& library) {
  // Read once per process: kitchens are parsed often in tests and planner runs.
  static const FormTable shipped_forms = FormTable::load(default_forms_path());
  return parse(document, file, library, shipped_forms);
}

Environment Environment::parse(const json& document, const std::string& file, const MotionLibrary& library,
                               const FormTable& forms) {
  check_schema(document, schemas::environment, file);
  Environment environment;
  environment.file = file;
  environment.name = document.value("name", "");
  environment.description = document.value("description", "");
  std::map<std::string, std::string> seen;  // normalised name -> JSON path where it was defined
  auto define = [&](const std::string& label, const std::string& path) {
    auto [at, fresh] = seen.emplace(normalize_label(label), path);
    if (!fresh) fail(file, path, "duplicate name '" + label + "' (first at " + at->second + ")");
  };
  if (document.contains("regions")) {
    for (size_t i = 0; i < document["regions"].size(); ++i) {
      const json& entry = document["regions"][i];
      Region region{entry["name"].get<std::string>(), {}, {}};
      define(region.name, json_path(json_path("/regions", i), "name"));
      if (entry.contains("center")) region.center = vector3(entry["center"]);
      if (entry.contains("size")) region.size = vector3(entry["size"]);
      environment.regions.push_back(std::move(region));
    }
  }
  for (size_t i = 0; i < document["hands"].size(); ++i) {
    const json& entry = document["hands"][i];
    Hand hand{entry["name"].get<std::string>(), entry.value("arm", ""), std::nullopt};
    define(hand.name, json_path(json_path("/hands", i), "name"));
    if (entry.contains("reaches")) {
      hand.reaches = entry["reaches"].get<std::vector<std::string>>();
      for (size_t r = 0; r < hand.reaches->size(); ++r)
        if (!environment.find_region((*hand.reaches)[r]))
          fail(file, json_path(json_path(json_path("/hands", i), "reaches"), r),
               hand.name + " reaches '" + (*hand.reaches)[r] + "', which is not a region of this kitchen");
    }
    environment.hands.push_back(std::move(hand));
  }
  const json& objects = document["objects"];
  for (size_t i = 0; i < objects.size(); ++i) {
    const json& entry = objects[i];
    const std::string base = json_path("/objects", i);
    EnvironmentObject object;
    object.name = entry["name"].get<std::string>();
    define(object.name, json_path(base, "name"));
    object.kind = object_kind(entry["type"].get<std::string>(), file, json_path(base, "type"));
    object.use = entry.value("use", "");
    if (entry.contains("form")) {
      object.form = *parse_form(entry["form"].get<std::string>());  // the schema allows only form names
    } else if (object.kind == EntityKind::Ingredient) {
      object.form = forms.form(object.name);
      object.form_inferred = true;
    }
    object.place = entry["place"].get<std::string>();
    if (entry.contains("status")) {
      object.attributes.emplace_back("status", entry["status"].get<std::string>());
      library.check_value("status", object.attributes.back().second, file, json_path(base, "status"));
    }
    if (entry.contains("attributes")) {
      for (const auto& [key, value] : entry["attributes"].items()) {
        const std::string path = json_path(json_path(base, "attributes"), key);
        if (key == "status" && entry.contains("status")) fail(file, path, "status is given twice");
        library.check_value(key, value.get<std::string>(), file, path);
        object.attributes.emplace_back(key, value.get<std::string>());
      }
    }
    if (entry.contains("geometry")) {
      const json& geometry = entry["geometry"];
      if (geometry["shape"] == "box") {
        object.geometry.shape = Geometry::Shape::Box;
        object.geometry.size = vector3(geometry["size"]);
      } else {
        object.geometry.shape = Geometry::Shape::Cylinder;
        object.geometry.radius = geometry["radius"].get<double>();
        object.geometry.height = geometry["height"].get<double>();
      }
    }
    if (entry.contains("position")) object.position = vector3(entry["position"]);
    if (entry.contains("reached_by")) object.reached_by = entry["reached_by"].get<std::vector<std::string>>();
    environment.objects.push_back(std::move(object));
  }

  // Places must exist and be able to hold things; listed contents and holdings must agree.
  std::vector<std::string> names;  // for a suggestion when a name is a slip
  for (const Hand& hand : environment.hands) names.push_back(hand.name);
  for (const Region& region : environment.regions) names.push_back(region.name);
  for (const EnvironmentObject& object : environment.objects) names.push_back(object.name);
  for (size_t i = 0; i < environment.objects.size(); ++i) {
    const EnvironmentObject& object = environment.objects[i];
    const std::string path = json_path(json_path("/objects", i), "place");
    if (const EnvironmentObject* holder = environment.find_object(object.place)) {
      if (!holder->holds_things())
        fail(file, path, object.name + " cannot be in " + holder->name + ", a " + std::string(kind_name(holder->kind)));
      const EnvironmentObject* up = holder;
      for (size_t depth = 0; up; ++depth, up = environment.find_object(up->place))
        if (up == &object || depth > environment.objects.size()) fail(file, path, object.name + " is inside itself");
    } else if (!environment.find_region(object.place) && !environment.find_hand(object.place)) {
      fail(file, path, "place '" + object.place + "' is not a region, hand or object of this kitchen" +
                           did_you_mean(object.place, names));
    }
    if (object.reached_by) {
      const std::string reach_path = json_path(json_path("/objects", i), "reached_by");
      if (!environment.find_region(object.place))
        fail(file, reach_path, object.name + " is in " + object.place + ": reached_by is for a thing standing on a region");
      std::vector<std::string> hand_names;
      for (const Hand& hand : environment.hands) hand_names.push_back(hand.name);
      for (size_t h = 0; h < object.reached_by->size(); ++h)
        if (!environment.find_hand((*object.reached_by)[h]))
          fail(file, json_path(reach_path, h),
               "'" + (*object.reached_by)[h] + "' is not a hand of this kitchen" + did_you_mean((*object.reached_by)[h], hand_names));
    }
    if (const Hand* hand = environment.find_hand(object.place)) {
      for (size_t j = 0; j < i; ++j)
        if (environment.find_hand(environment.objects[j].place) == hand)
          fail(file, path, hand->name + " cannot hold both " + environment.objects[j].name + " and " + object.name);
    }
  }
  for (size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i].contains("contents")) continue;
    const std::string base = json_path(json_path("/objects", i), "contents");
    const EnvironmentObject& container = environment.objects[i];
    const auto listed = objects[i]["contents"].get<std::vector<std::string>>();
    for (size_t j = 0; j < listed.size(); ++j) {
      const EnvironmentObject* inside = environment.find_object(listed[j]);
      if (!inside)
        fail(file, json_path(base, j), "'" + listed[j] + "' is not an object of this kitchen" + did_you_mean(listed[j], names));
      if (normalize_label(inside->place) != normalize_label(container.name))
        fail(file, json_path(base, j), container.name + " lists " + inside->name + ", whose place is " + inside->place);
    }
    for (const EnvironmentObject& other : environment.objects) {
      if (normalize_label(other.place) != normalize_label(container.name)) continue;
      bool found = false;
      for (const std::string& name : listed) found = found || normalize_label(name) == normalize_label(other.name);
      if (!found) fail(file, base, container.name + " does not list " + other.name + ", whose place is " + container.name);
    }
  }
  for (size_t i = 0; i < document["hands"].size(); ++i) {
    const json& entry = document["hands"][i];
    if (!entry.contains("holding")) continue;
    const std::string path = json_path(json_path("/hands", i), "holding");
    const std::string holding = entry["holding"].get<std::string>();
    const Hand& hand = environment.hands[i];
    const EnvironmentObject* held = nullptr;
    for (const EnvironmentObject& object : environment.objects)
      if (environment.find_hand(object.place) == &hand) held = &object;
    if (holding == "empty") {
      if (held) fail(file, path, hand.name + " is said to be empty, but " + held->name + " is in it");
    } else if (!held || normalize_label(held->name) != normalize_label(holding)) {
      fail(file, path, hand.name + " is said to hold " + holding + ", but " +
                           (held ? held->name + " is in it" : std::string("no object's place is this hand")));
    }
  }
  return environment;
}

json Environment::to_json() const {
  json document = json::object();
  if (!name.empty()) document["name"] = name;
  if (!description.empty()) document["description"] = description;
  json region_list = json::array();
  for (const Region& region : regions) {
    json entry = {{"name", region.name}};
    if (region.center) entry["center"] = task::to_json(*region.center);
    if (region.size) entry["size"] = task::to_json(*region.size);
    region_list.push_back(std::move(entry));
  }
  document["regions"] = std::move(region_list);
  json hand_list = json::array();
  for (const Hand& hand : hands) {
    json entry = {{"name", hand.name}};
    if (!hand.arm.empty()) entry["arm"] = hand.arm;
    if (hand.reaches) entry["reaches"] = *hand.reaches;
    std::string holding = "empty";
    for (const EnvironmentObject& object : objects)
      if (find_hand(object.place) == &hand) holding = object.name;
    entry["holding"] = holding;
    hand_list.push_back(std::move(entry));
  }
  document["hands"] = std::move(hand_list);
  json object_list = json::array();
  for (const EnvironmentObject& object : objects) {
    json entry = {{"name", object.name}, {"type", std::string(kind_name(object.kind))}};
    if (!object.use.empty()) entry["use"] = object.use;
    if (!object.form_inferred && (object.kind == EntityKind::Ingredient || object.form != PhysicalForm::Solid))
      entry["form"] = std::string(form_name(object.form));
    entry["place"] = object.place;
    json extra = json::object();
    for (const auto& [key, value] : object.attributes) {
      if (key == "status") entry["status"] = value;
      else extra[key] = value;
    }
    if (!extra.empty()) entry["attributes"] = std::move(extra);
    if (object.holds_things()) {
      json contents = json::array();
      for (const EnvironmentObject& other : objects)
        if (normalize_label(other.place) == normalize_label(object.name)) contents.push_back(other.name);
      if (!contents.empty()) entry["contents"] = std::move(contents);
    }
    if (object.geometry.shape == Geometry::Shape::Box) {
      entry["geometry"] = {{"shape", "box"}, {"size", task::to_json(object.geometry.size)}};
    } else if (object.geometry.shape == Geometry::Shape::Cylinder) {
      entry["geometry"] = {{"shape", "cylinder"}, {"radius", object.geometry.radius}, {"height", object.geometry.height}};
    }
    if (object.position) entry["position"] = task::to_json(*object.position);
    if (object.reached_by) entry["reached_by"] = *object.reached_by;
    object_list.push_back(std::move(entry));
  }
  document["objects"] = std::move(object_list);
  return document;
}

}  // namespace foonkb::task
