// Targets: a recipe as scenes, each with the object states that must hold at its end (what the
// video shows), read from data/recipes/<name>/targets.json (schema data/schemas/targets.schema.json).
// The video importer writes this format; the planners read it. Scenes marked relevant = false
// (title cards, talk) carry no targets the planner must reach.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace foonkb::task {

class MotionLibrary;

// One target object node: an object or hand and the attribute values it must have.
// Attributes: place, holding (hands; "empty" or an object), status and other declared ones;
// contents (containers) compares as a set and must match exactly.
struct TargetState {
  std::string object;
  std::vector<std::pair<std::string, std::string>> attributes;  // file order
  std::optional<std::vector<std::string>> contents;
};

// One scene of the video and the target states that hold at its end.
struct TargetScene {
  std::string subtitle;     // as read or recognised, may be empty
  std::string description;  // what happens, in plain words
  double start = 0, end = 0;  // seconds into the video
  bool relevant = true;
  std::vector<TargetState> targets;
};

struct Targets {
  std::string recipe;  // "gyudon"
  std::string title;   // "Gyudon (beef bowl)"
  std::string video;   // path of the source video, may be empty
  std::vector<TargetScene> scenes;
  std::string file;

  // Reads and checks a file (schema, times, attributes the library declares). Names of objects
  // are checked against an environment by the planner, which reports unknown ones.
  static Targets load(const std::filesystem::path& file, const MotionLibrary& library);
  static Targets parse(const nlohmann::json& document, const std::string& file,
                       const MotionLibrary& library);
  nlohmann::json to_json() const;
};

}  // namespace foonkb::task
