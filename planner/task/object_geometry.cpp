#include "planner/task/object_geometry.h"

#include "planner/task/json_input.h"
#include "planner/task/physical_form.h"
#include "src/model/identity.h"

namespace foonkb::task {

ObjectClassTable ObjectClassTable::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  return parse(read_json_file(file, "object geometry table"), name);
}

ObjectClassTable ObjectClassTable::parse(const nlohmann::json& document, const std::string& file) {
  check_schema(document, schemas::object_geometry, file);
  ObjectClassTable table;
  std::map<std::string, std::string, std::less<>> first_path;  // label -> where it was first given
  const nlohmann::json& classes = document["classes"];
  for (size_t i = 0; i < classes.size(); ++i) {
    const nlohmann::json& entry = classes[i];
    const std::string path = json_path("/classes", i);
    ObjectClass object_class;
    object_class.name = entry["name"].get<std::string>();
    object_class.kind = *parse_object_kind(entry["type"].get<std::string>());
    object_class.use = entry.value("use", "");
    const nlohmann::json& geometry = entry["geometry"];
    if (geometry["shape"] == "box") {
      object_class.geometry.shape = Geometry::Shape::Box;
      for (size_t axis = 0; axis < 3; ++axis) object_class.geometry.size[axis] = geometry["size"][axis].get<double>();
    } else {
      object_class.geometry.shape = Geometry::Shape::Cylinder;
      object_class.geometry.radius = geometry["radius"].get<double>();
      object_class.geometry.height = geometry["height"].get<double>();
    }
    for (const ObjectClass& earlier : table.classes_)
      if (earlier.name == object_class.name) fail(file, json_path(path, "name"), "class '" + earlier.name + "' is given twice");
    const nlohmann::json& labels = entry["labels"];
    for (size_t j = 0; j < labels.size(); ++j) {
      const std::string label_path = json_path(json_path(path, "labels"), j);
      const std::string label = normalize_label(labels[j].get<std::string>());
      if (auto [at, inserted] = first_path.emplace(label, label_path); !inserted)
        fail(file, label_path, "'" + label + "' has a class already at " + at->second);
      table.by_label_.emplace(label, table.classes_.size());
    }
    table.classes_.push_back(std::move(object_class));
  }
  const std::string default_name = document["default"].get<std::string>();
  bool found = false;
  for (size_t i = 0; i < table.classes_.size() && !found; ++i)
    if (table.classes_[i].name == default_name) table.default_class_ = i, found = true;
  if (!found) fail(file, "/default", "no class is named '" + default_name + "'");
  return table;
}

const ObjectClass& ObjectClassTable::classify(std::string_view label) const {
  const std::string normalized = normalize_label(label);
  for (size_t start = 0; start != std::string::npos;) {
    const std::string ending = normalized.substr(start);
    for (const std::string& candidate : {ending, with_singular_head(ending)})
      if (auto found = by_label_.find(candidate); found != by_label_.end()) return classes_[found->second];
    const size_t space = normalized.find(' ', start);
    start = space == std::string::npos ? std::string::npos : space + 1;
  }
  return classes_[default_class_];
}

std::array<double, 2> footprint(const Geometry& geometry) {
  switch (geometry.shape) {
    case Geometry::Shape::Box: return {geometry.size[0], geometry.size[1]};
    case Geometry::Shape::Cylinder: return {2 * geometry.radius, 2 * geometry.radius};
    case Geometry::Shape::None: break;
  }
  return {0.05, 0.05};
}

std::filesystem::path default_object_geometry_path() { return default_data_file("object_geometry.json"); }

}  // namespace foonkb::task
