// GroundingMap: the universe's vocabulary in the robot's, read from data/grounding.json (schema
// data/schemas/grounding.schema.json). It is what lets a FOON recipe's unit become robot work:
// - a motion label grounds to robot motions of the motion library, or to the human, with the reason.
//   Rules after the entries: a trailing '*' (a unit bundling sub-actions) is dropped; "A and B" is
//   A's motions then B's when the robot does both, else the human's with the first human part's
//   reason; a label whose first word has an entry grounds as that word ("cut open" as "cut").
// - a state label, with its shape (a bracketed related object, ingredients, or neither), grounds to a
//   robot attribute and value (place, contents, status, power, lid, form), or is ignored, with the
//   reason. Rules after the entries: the label without a parenthesis ("off (ready)"), without a word
//   of degree ("partly cooked", "half-peeled"), its first word ("cut in pieces"), its last ("ring shaped").
// - an object label meets its synonyms in one canonical label ("skillet", "pan" -> "frying pan").
// A map naming a robot motion that is neither in the library nor among its planned_motions is refused
// (Error(BadInput) naming the motion, the file and the JSON path); a label grounded to a planned
// motion the library lacks goes to the human, saying so.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/task/motion_library.h"
#include "src/model/foon.h"

namespace foonkb::task {

// How a label got its grounding: an entry of the map names it, or a rule reduced it to entries.
enum class Decision : uint8_t { Entry, Rule };

struct MotionGrounding {
  std::vector<std::string> robot_motions;  // the library's names, in order; empty: a human step
  std::string human_reason;                // why the robot cannot, for a human step
  std::string planned_motion;              // the planned motion the library lacks, when that is the reason
  Decision decision = Decision::Entry;
  std::string entry_path;  // JSON path of the entry that decided (the first, for "A and B")
  bool by_robot() const { return !robot_motions.empty(); }
};

struct StateGrounding {
  std::string attribute;  // empty when the state is ignored
  // One value ("cut", "on", "liquid"); for place and contents the objects' canonical labels
  // (contents with no object: "empty").
  std::vector<std::string> values;
  std::string ignored_reason;
  Decision decision = Decision::Entry;
  std::string entry_path;
  bool ignored() const { return attribute.empty(); }
};

class GroundingMap {
 public:
  // Reads, schema-checks and loads a map, checking its robot motions against `library`.
  static GroundingMap load(const std::filesystem::path& file, const MotionLibrary& library);
  static GroundingMap parse(const nlohmann::json& document, const std::string& file, const MotionLibrary& library);

  const std::string& file() const { return file_; }
  // nullopt when neither an entry nor a rule decides the label.
  std::optional<MotionGrounding> ground_motion(std::string_view label) const;
  std::optional<StateGrounding> ground_state(const State& state) const;
  // The synonym group's label (also for a plural synonym), else the normalised label itself.
  std::string canonical_object(std::string_view label) const;

  // The labels entries of the map name (not those only a rule reduces), for vocabularies built on it.
  const std::map<std::string, MotionGrounding, std::less<>>& motion_entries() const { return motions_; }
  // Every synonym of the group `label` is in (the label itself included), normalised; {label} alone
  // when no group holds it.
  std::vector<std::string> object_synonyms(std::string_view label) const;

 private:
  // A state entry applies to states of one shape, or of any.
  enum Shape : uint8_t { AnyShape, Related, Ingredients, Bare, kShapes };
  struct StateEntry {
    std::string attribute, value, ignored_reason, path;
    bool value_from_objects = false;
  };

  std::optional<MotionGrounding> resolve_motion(const std::string& label) const;
  const StateEntry* find_state(const std::string& label, Shape shape) const;

  std::string file_;
  std::map<std::string, MotionGrounding, std::less<>> motions_;           // label -> its entry's grounding
  std::map<std::string, std::array<std::optional<StateEntry>, kShapes>, std::less<>> states_;
  std::vector<std::string> state_prefixes_;
  std::map<std::string, std::string, std::less<>> canonical_objects_;  // synonym -> group label
};

// data/grounding.json: $FOONKB_GROUNDING, else $FOONKB_DATA_DIR/grounding.json, else the source tree's.
std::filesystem::path default_grounding_path();

}  // namespace foonkb::task
