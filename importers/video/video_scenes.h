// preprocess_video: the video half of ingest in one streaming pass. Frames are sampled (default
// 2 per second), each sample's subtitle is read by OCR (or looked up in a subtitle file), readings
// are merged into subtitles, the video is split into scenes at subtitle changes, each scene gets a
// 3x3 key-frame grid in the work folder, and every scene is classified with the lexicon.
// The result is what scenes.json holds; it can be written and read back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "importers/video/frames.h"
#include "src/model/lexicon.h"
#include "importers/video/scenes.h"
#include "importers/video/subtitle.h"
#include "importers/video/subtitle_merger.h"
#include "importers/video/subtitle_ocr.h"

namespace foonkb::video {

struct PreprocessSettings {
  double sample_rate = 2;                  // sampled frames per second
  OcrSettings ocr;                         // language and band search
  std::filesystem::path subtitle_file;     // .srt/.vtt instead of OCR when set
  MergeSettings merge;
  SceneSettings scenes;
  std::filesystem::path grid_folder;       // where scene_NN.jpg go; none written when empty
  int grid_long_side = 1024;               // pixels, long side of a grid
};

struct PreprocessProgress {
  int64_t frames_decoded = 0, frames_announced = 0;
  size_t samples = 0, subtitles = 0, scenes = 0;
};

struct VideoScenes {
  VideoInfo video;
  double duration = 0;        // seconds actually decoded
  int64_t frames_decoded = 0;
  size_t samples = 0;
  double sample_step = 0.5;   // seconds between samples
  std::string subtitle_source;  // "ocr:jpn", or the subtitle file's path
  size_t ocr_runs = 0;          // Tesseract recognitions (the rest of the samples reused a reading)
  std::vector<Subtitle> subtitles;
  std::vector<VideoScene> scenes;
  bool truncated = false;             // the stream ended well before its header's duration
  std::vector<std::string> warnings;  // e.g. no subtitle found, video shorter than announced
};

// Error(NotFound/BadInput) for a missing or unreadable video, a video without a decodable frame,
// a bad subtitle file; a video without subtitles gives scenes and a warning that says so.
VideoScenes preprocess_video(const std::filesystem::path& video, const PreprocessSettings& settings,
                             const Lexicon& lexicon,
                             const std::function<void(const PreprocessProgress&)>& progress = {});

void to_json(nlohmann::json& json, const VideoScenes& scenes);
void from_json(const nlohmann::json& json, VideoScenes& scenes);

}  // namespace foonkb::video
