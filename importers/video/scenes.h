// Video scenes: the video split at subtitle changes. SceneSplitter works online on the sampled frames:
// each run of samples showing one subtitle is a scene; a pause without subtitle shorter than
// `min_gap` seconds belongs to the scene before it, a longer one is a scene of its own. Scenes tile
// the video from 0 to its end. Where no subtitle is shown, a cut (most of the picture changing
// between two samples: a title card giving way to the kitchen) starts a new scene too. classify_scene() then decides what a scene is, by text similarity
// of its subtitle with the allowed actions (the lexicon): a subtitle naming an action is cooking;
// one naming none is talk; a scene without subtitle is cooking when the picture moves, else a
// title card or still. Talk and titles are irrelevant.
#pragma once

#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "importers/video/key_frames.h"
#include "src/model/lexicon.h"

namespace foonkb::video {

enum class SceneKind { Cooking, Talk, Title };
const char* scene_kind_name(SceneKind kind);

struct VideoScene {
  int index = 0;                // 1-based, in video order
  double start = 0, end = 0;    // seconds
  int subtitle_index = -1;      // into the subtitles, -1 when the scene has none
  std::string subtitle;         // its text, "" when none
  SceneKind kind = SceneKind::Cooking;
  bool relevant = true;
  std::string reason;           // why it is (ir)relevant, in words
  std::vector<TermMatch> actions, objects;  // lexicon matches in the subtitle
  double activity = 0;          // mean fraction of picture changing between samples
  std::string grid;             // file name of its 3x3 key-frame grid in the work folder, "" when none
};

struct SceneSettings {
  double min_gap = 1.0;            // seconds without subtitle that make a scene of their own
  double cooking_activity = 0.004; // mean activity above which a scene without subtitle is cooking
  double cut_activity = 0.5;       // activity at or above which a sample without subtitle is a cut
};

// A finished span of samples, with key frames for its grid.
struct SceneSpan {
  double start = 0, end = 0;
  int subtitle_index = -1;
  double activity = 0;
  std::vector<cv::Mat> key_frames;  // nine thumbnails spread over the span
};

class SceneSplitter {
 public:
  SceneSplitter(double step, SceneSettings settings, std::function<void(SceneSpan&&)> on_scene);
  // One sample: its time, the subtitle it shows (-1 none), its activity, its thumbnail.
  void push(double seconds, int subtitle_index, double activity, const cv::Mat& thumbnail);
  void finish(double end_seconds);

 private:
  struct Run {
    double start = 0;
    int subtitle_index = -1;
    double activity_sum = 0;
    size_t samples = 0;
    KeyFrameReservoir frames;
    void add(double activity, const cv::Mat& thumbnail);
    void absorb(Run&& later);
  };
  void close(double end_seconds);

  double step_;
  SceneSettings settings_;
  std::function<void(SceneSpan&&)> on_scene_;
  std::optional<Run> current_, gap_;
  bool first_ = true;
};

// Fills kind, relevance, reason and lexicon matches of a scene whose subtitle is set.
void classify_scene(VideoScene& scene, const Lexicon& lexicon, const SceneSettings& settings);

void to_json(nlohmann::json& json, const VideoScene& scene);
void from_json(const nlohmann::json& json, VideoScene& scene);

}  // namespace foonkb::video
