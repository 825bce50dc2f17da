// ObjectClassTable: what a kitchen object of a given label is by default (its environment type, the
// use the motion library asks of it, its size), read from data/object_geometry.json (schema
// data/schemas/object_geometry.schema.json). Kitchens generated for a task tree take their objects'
// types and geometry from it. A label takes the class of its longest ending that a class lists (the
// whole label, else down to its head noun, also in the singular), else the table's default class,
// as FormTable does for forms: deterministic and offline.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "planner/task/environment.h"

namespace foonkb::task {

struct ObjectClass {
  std::string name;  // "cutting tool"
  EntityKind kind = EntityKind::Ingredient;
  std::string use;   // may be empty
  Geometry geometry;
};

class ObjectClassTable {
 public:
  // Reads and schema-checks a table; errors name the file and the JSON path.
  static ObjectClassTable load(const std::filesystem::path& file);
  static ObjectClassTable parse(const nlohmann::json& document, const std::string& file);

  const ObjectClass& classify(std::string_view label) const;

 private:
  std::vector<ObjectClass> classes_;
  std::map<std::string, size_t, std::less<>> by_label_;  // normalised label or ending -> class index
  size_t default_class_ = 0;
};

// The footprint of a geometry on the table: its extents along x and y (none: a 5 cm square).
std::array<double, 2> footprint(const Geometry& geometry);

// data/object_geometry.json: $FOONKB_DATA_DIR/object_geometry.json, else the source tree's data folder.
std::filesystem::path default_object_geometry_path();

}  // namespace foonkb::task
