// SubtitleMerger: turns the OCR readings of consecutive sampled frames into subtitles with time
// spans, online. A reading that is the same or nearly the same (similarity of the comparable forms
// at least `same_text`) as the open subtitle extends it; a short dropout (up to `max_gap` samples
// without text) does not end it. The subtitle's text is its most frequent reading.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "importers/video/subtitle.h"

namespace foonkb::video {

struct MergeSettings {
  double same_text = 0.7;  // similarity at or above which two readings are one subtitle
  int max_gap = 1;         // samples without text that may interrupt one subtitle
};

class SubtitleMerger {
 public:
  SubtitleMerger(double step, MergeSettings settings = {});

  // Feeds the reading of the sample at `seconds` ("" for none); returns the index (into
  // subtitles()) of the subtitle it belongs to, or -1 when it shows none.
  int push(double seconds, const std::string& reading);
  // Closes the open subtitle at the end of the video.
  void finish(double end_seconds);

  // Subtitles so far; the last one may still be open until finish().
  const std::vector<Subtitle>& subtitles() const { return subtitles_; }

 private:
  void close();

  double step_;
  MergeSettings settings_;
  std::vector<Subtitle> subtitles_;
  bool open_ = false;
  int gap_ = 0;
  std::u32string open_text_;                 // comparable form of the open subtitle's first reading
  std::map<std::string, size_t> readings_;   // the open subtitle's distinct readings and their counts
};

}  // namespace foonkb::video
