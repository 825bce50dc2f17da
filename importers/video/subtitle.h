// Subtitle: one piece of text on screen with its time span, from a subtitle file or merged from
// OCR readings of consecutive frames. read_subtitle_file() reads SubRip (.srt) and WebVTT (.vtt):
// UTF-8 only, and a malformed timestamp, a cue that ends before it starts, overlapping cues or
// bytes that are not UTF-8 are refused with Error(BadInput) naming file:line.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace foonkb::video {

struct Subtitle {
  double start = 0, end = 0;  // seconds; visible on [start, end)
  std::string text;           // UTF-8, lines joined by one space
  int line = 0;               // 1-based line of the cue in its file, 0 for OCR
  size_t samples = 0;         // sampled frames that read it (OCR), 0 for a file
};

std::vector<Subtitle> read_subtitle_file(const std::filesystem::path& file);

// The cue visible at `seconds`, or nullptr. `cues` sorted by start, not overlapping.
const Subtitle* cue_at(const std::vector<Subtitle>& cues, double seconds);

void to_json(nlohmann::json& json, const Subtitle& subtitle);
void from_json(const nlohmann::json& json, Subtitle& subtitle);

}  // namespace foonkb::video
