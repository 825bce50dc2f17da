// MotionLibrary: the robot's motions as FOON functional units with variables, read from
// data/motion_library.json (schema data/schemas/motion_library.schema.json, format in
// docs/formats.md).
// A motion has typed variables (?object, ?hand, ?location ...), input nodes (conditions on the
// attributes of the bound things: the preconditions), output nodes (effects) and a manipulation:
// what the arm does, which the motion planner dispatches on. The validator and the planners know
// motions only through this file, so a new motion (Chop, Stir) is a data edit.
// Loading checks every entry (unknown variable or attribute, an effect on an attribute nobody
// declares, a duplicate motion) and throws Error(BadInput) naming the file and the JSON path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foonkb::task {

// What a name in the kitchen is. Objects are the last four (the environment's "type").
enum class EntityKind : uint8_t { Hand, Region, Ingredient, Container, Tool, Machine };
inline constexpr int kEntityKinds = 6;
using KindMask = uint8_t;  // bit (1 << EntityKind)
constexpr KindMask kind_bit(EntityKind kind) { return KindMask(1u << static_cast<int>(kind)); }
std::string_view kind_name(EntityKind kind);  // "hand", "region", "ingredient", ...

// Built-in attributes: place (where an object is: a region, a container, a machine or a hand; the
// only writable built-in), holding (a hand's object, derived from place), contents (a container's
// objects, derived from place), type and use (fixed by the environment), reaches (a hand's regions,
// fixed by the environment: "reaches": "?location" holds when the hand reaches the region the bound
// thing stands in, following places up through containers and machines). Further state attributes
// (status, power ...) are declared by the library with a closed value set; values[0] is the default.
struct AttributeSpec {
  std::string name;
  std::vector<std::string> values;
  std::string description;
};

struct Variable {
  std::string name;  // with the '?', e.g. "?hand"
  KindMask kinds = 0;
  std::string description;
};

// An operand: a variable of the motion, or a literal (a value, an entity name, or "empty").
struct Operand {
  int variable = -1;  // index into Motion::variables, -1 for a literal
  std::string literal;
};

enum class ConditionOp : uint8_t {
  Equals,     // "holding": "empty", "place": "?location"
  NotEquals,  // {"not": "empty"}
  OneOf,      // {"one_of": ["whole", "cut"]}
  Includes,   // contents only: {"includes": "?object"}
};

// One attribute requirement of an input node.
struct Condition {
  int variable = 0;  // the node: index into Motion::variables
  std::string attribute;
  ConditionOp op = ConditionOp::Equals;
  std::vector<Operand> operands;  // one, except for OneOf
  std::string path;               // JSON path in the library file, for messages
};

// One attribute change of an output node; on_contents applies it to every object inside the
// node (a Pour moves the whole contents, a Mix mixes everything in the bowl).
struct Effect {
  int variable = 0;
  bool on_contents = false;
  std::string attribute;
  Operand value;
  std::string path;
};

// What the arm does in a motion. Every kind acts with `hand` on `object`:
//   Grasp    closes the empty gripper on `object`, which stands at `location`, and lifts it
//   Release  puts the held `object` down on or into `location`
//   Pour     tips the held container `object` over the container `location`, which receives its contents
//   Cut      strokes the held tool down through `object` to just above `location`, the support it lies on
//   Stir     dips the held tool into the container `object` and draws it back out
//   Press    moves the empty gripper down onto the top of `object` (a machine's switch, a lid's knob)
//            and back up
enum class ManipulationKind : uint8_t { Grasp, Release, Pour, Cut, Stir, Press };
std::string_view manipulation_name(ManipulationKind kind);  // "grasp", "release", ...
// Does the kind act on a `location` besides its object?
bool takes_location(ManipulationKind kind);

// The manipulation of a motion: its kind, and the variables (indexes into Motion::variables) that
// play its roles; location is -1 for a kind that takes none.
struct Manipulation {
  ManipulationKind kind = ManipulationKind::Grasp;
  int hand = -1, object = -1, location = -1;
};

struct Motion {
  std::string name, description;
  std::vector<Variable> variables;  // declared order = argument order of the text plan form
  std::vector<Condition> conditions;
  std::vector<Effect> effects;
  Manipulation manipulation;
  int variable_index(std::string_view name) const;  // name with or without '?', -1 when absent
};

class MotionLibrary {
 public:
  // Reads, schema-checks and loads a library file.
  static MotionLibrary load(const std::filesystem::path& file);
  // Loads from a parsed document; `file` names it in errors.
  static MotionLibrary parse(const nlohmann::json& document, const std::string& file);

  const std::string& file() const { return file_; }
  const std::vector<AttributeSpec>& attributes() const { return attributes_; }
  const std::vector<Motion>& motions() const { return motions_; }
  // Case-insensitive; nullptr when absent.
  const Motion* find_motion(std::string_view name) const;
  const AttributeSpec* find_attribute(std::string_view name) const;
  // Throws Error(BadInput) at `file` and JSON `path` unless `value` is a value of the declared attribute.
  void check_value(const std::string& attribute, const std::string& value, const std::string& file,
                   const std::string& path) const;
  int motion_index(std::string_view name) const;  // -1 when absent
  // Does some motion set the declared attribute to this literal value? ("status" "cut": Cut does;
  // "status" "raw": none does, raw is only how a thing can start out.)
  bool sets_value(std::string_view attribute, std::string_view value) const;

 private:
  std::string file_;
  std::vector<AttributeSpec> attributes_;
  std::vector<Motion> motions_;
};

// The default library, data/motion_library.json: $FOONKB_MOTION_LIBRARY, else $FOONKB_DATA_DIR/
// motion_library.json, else the source tree's data folder.
std::filesystem::path default_motion_library_path();

}  // namespace foonkb::task
