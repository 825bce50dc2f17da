// Environment: the robot's kitchen as object nodes, read from data/environments/*.json (schema
// data/schemas/environment.schema.json). Regions (Left storage, Right storage, Workspace), hands
// (one per arm, each with the regions it reaches) and objects, each object with its type (ingredient, container, tool, machine),
// place (a region, a container, a machine or a hand), status and other attributes the motion
// library declares. Containers' contents and hands' holdings are derived from the places; a file
// may list them too, and then they must agree. Geometry is optional and only for motion planning:
// world frame in metres, table top at z = 0, the two UR3e arms at the table's long side.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/task/motion_library.h"
#include "planner/task/physical_form.h"

namespace foonkb::task {

using Vector3 = std::array<double, 3>;

// A region of the table: an axis-aligned box, center and full extents.
struct Region {
  std::string name;
  std::optional<Vector3> center, size;
};

struct Hand {
  std::string name;  // "Left hand"
  std::string arm;   // "left" or "right": which robot arm it ends
  // The regions the arm can work in (a UR3e reaches about 0.5 m from its base); none given = all.
  std::optional<std::vector<std::string>> reaches;
};

// {"shape":"box","size":[x,y,z]} or {"shape":"cylinder","radius":r,"height":h}.
struct Geometry {
  enum class Shape { None, Box, Cylinder };
  Shape shape = Shape::None;
  Vector3 size{0, 0, 0};  // box extents
  double radius = 0, height = 0;
};

// The object kind a "type" names (ingredient, container, tool or machine); nullopt for any other.
std::optional<EntityKind> parse_object_kind(std::string_view type);

struct EnvironmentObject {
  std::string name;
  EntityKind kind = EntityKind::Ingredient;  // the file's "type": ingredient, container, tool or machine
  std::string use;    // what a tool is for ("cut", "mix", "stir"); may be empty
  // The file's "form"; absent: an ingredient's from the FormTable by its name, anything else solid.
  PhysicalForm form = PhysicalForm::Solid;
  bool form_inferred = false;  // an ingredient whose form came from the FormTable
  std::string place;  // a region, container, machine or hand name
  // Library-declared state attributes ("status", "power" ...), in file order; omitted = default.
  std::vector<std::pair<std::string, std::string>> attributes;
  Geometry geometry;
  std::optional<Vector3> position;  // world frame; none = a default slot of its region
  // The hands that reach the object where it stands at the start, on its region (the arm's inverse
  // kinematics decides, not the region: one end of a shared table may be out of one arm's range).
  // Holds while it stays on that region; none given = every hand that reaches the region.
  std::optional<std::vector<std::string>> reached_by;

  bool holds_things() const { return kind == EntityKind::Container || kind == EntityKind::Machine; }
  // Puts it at `new_place`: what said where it stood (position, reached_by) says nothing there.
  // Its own place (in any spelling) leaves it where it is.
  void move_to(const std::string& new_place);
};

// A step the motion layer found no motion for, as a constraint on the task level: `hand` cannot do
// `motion` with `object` at, onto or into `location` (the roles of the motion's manipulation; empty
// for a motion without a location). Not read from or written to a kitchen file: the motion feedback
// of cook adds them to the kitchen a segment is re-planned in.
struct MotionRefusal {
  std::string hand, motion, object, location;
  std::string reason;  // the motion layer's failure, for the validator's feedback
};

struct Environment {
  std::string name, description;
  std::vector<Region> regions;
  std::vector<Hand> hands;
  std::vector<EnvironmentObject> objects;
  std::vector<MotionRefusal> refusals;
  std::string file;  // where it was read from, for messages

  // Reads and checks a file: schema, unique names, places that exist, contents and holdings that
  // agree with the places, attribute values the library declares. Error(BadInput) with JSON path.
  // Forms not in the file come from `forms`, by default the shipped data/forms.json.
  static Environment load(const std::filesystem::path& file, const MotionLibrary& library);
  static Environment parse(const nlohmann::json& document, const std::string& file,
                           const MotionLibrary& library);
  static Environment parse(const nlohmann::json& document, const std::string& file,
                           const MotionLibrary& library, const FormTable& forms);
  nlohmann::json to_json() const;  // contents and holdings written out

  // "water (liquid)" for each object whose form was inferred, in file order: for a plan's notes.
  std::vector<std::string> inferred_forms() const;

  // Case-insensitive look-ups; nullptr when absent.
  const EnvironmentObject* find_object(std::string_view name) const;
  const Region* find_region(std::string_view name) const;
  const Hand* find_hand(std::string_view name) const;
  // The value of a declared attribute of an object, or "" when the object does not set it.
  static std::string attribute(const EnvironmentObject& object, std::string_view name);
};

}  // namespace foonkb::task
