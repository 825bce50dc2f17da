// The FOON model values: states, object nodes, motion nodes, functional units, and a recipe
// (one source's units with their provenance). Identity is defined in identity.h, not here:
// fields marked "attribute" are carried along but never decide whether two values are one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace foonkb {

// A state such as "sliced", "contains{jelly, peanut butter}" or "on[plate]".
struct State {
  std::string label;
  std::vector<std::string> ingredients;  // a set: normalised, sorted, unique (see identity.h)
  std::string related;                   // related object, empty when none
  int foon_id = -1;                      // attribute: the dataset's S id
};

// An object and the set of its states (sorted by state key, unique).
struct ObjectNode {
  std::string label;
  std::vector<State> states;
  int foon_id = -1;  // attribute: the dataset's O id
};

// An object node as it takes part in a unit.
struct UnitObject {
  ObjectNode node;
  bool in_motion = false;
  std::optional<std::string> category_tag;  // attribute: the dish-category tag of a recipe's goal
};

// Inputs -> motion -> outputs.
struct FunctionalUnit {
  std::vector<UnitObject> inputs;
  std::string motion;  // a label ending in '*' marks a unit bundling several sub-actions
  std::vector<UnitObject> outputs;
  int motion_foon_id = -1;  // attribute: the dataset's M id
};

// Where a unit occurs in its source: position, line, and the time span as written and in seconds.
struct UnitSpan {
  int position = 0;  // 0-based index of the unit in its source
  int line = 0;      // 1-based line where the unit starts, 0 when not line-oriented
  std::string start_raw, end_raw;
  std::optional<double> start_seconds, end_seconds;
};

struct UnitOccurrence {
  FunctionalUnit unit;
  UnitSpan span;
};

// What a set of units came from: a FOON file, a video, a plan.
struct Source {
  std::string kind;          // "foon-text", "foon-json", "video", "plan"
  std::string name;          // recipe name, e.g. "0024-peanut_butter_and_jelly"
  std::string path;          // as given by the user
  std::string content_hash;  // identity of the source: same kind and hash = same source
  std::string details_json;  // kind-specific facts as a JSON object text (duration, planner, model...)
};

// The first dataset id free in each vocabulary. A writer gives a value without a dataset id one from
// here on, so that no id it writes means something else in the sources the ids came from.
struct NextFoonIds {
  int object = 0, state = 0, motion = 0;
};

struct Recipe {
  Source source;
  std::vector<UnitOccurrence> units;
  std::vector<std::string> warnings;  // "file:line: text", for things parsed with a fallback
};

}  // namespace foonkb
