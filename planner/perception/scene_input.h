// What target estimation reads of a video's scenes: each scene's time span, subtitle, relevance,
// the lexicon's matches in the subtitle and its key-frame grid. It is read from the scenes.json
// form that video preprocessing writes (importers/video/video_scenes.h): that format is the
// contract between the two stages, so perception needs the format, not the video importer.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/model/lexicon.h"

namespace foonkb::perception {

struct SceneInput {
  int index = 0;               // 1-based, in video order
  double start = 0, end = 0;   // seconds
  std::string subtitle;        // "" when none
  bool relevant = true;
  std::string reason;          // why it is (ir)relevant, in words
  std::vector<TermMatch> actions, objects;  // lexicon matches in the subtitle
  std::string grid;            // file name of its 3x3 key-frame grid, "" when none
};

struct VideoInput {
  std::string video;           // path of the source video
  std::vector<SceneInput> scenes;
};

// From a scenes.json document, or a video scenes value converted to JSON; the fields the
// estimators do not read are ignored.
void from_json(const nlohmann::json& json, SceneInput& scene);
void from_json(const nlohmann::json& json, VideoInput& input);

}  // namespace foonkb::perception
