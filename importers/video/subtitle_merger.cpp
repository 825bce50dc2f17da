#include "importers/video/subtitle_merger.h"

#include <algorithm>

#include "src/model/text.h"

namespace foonkb::video {

SubtitleMerger::SubtitleMerger(double step, MergeSettings settings) : step_(step), settings_(settings) {}

int SubtitleMerger::push(double seconds, const std::string& reading) {
  const std::u32string form = comparable(reading);
  if (form.empty()) {
    if (open_ && ++gap_ > settings_.max_gap) close();
    return -1;
  }
  if (open_ && similarity(form, open_text_) < settings_.same_text) close();
  if (!open_) {
    Subtitle subtitle;
    subtitle.start = seconds;
    subtitles_.push_back(subtitle);
    open_ = true;
    open_text_ = form;
    readings_.clear();
  }
  gap_ = 0;
  ++readings_[reading];
  Subtitle& current = subtitles_.back();
  ++current.samples;
  current.end = seconds + step_;
  // The most frequent reading so far; ties go to the earlier-sorted text, so results are stable.
  current.text = std::max_element(readings_.begin(), readings_.end(), [](const auto& a, const auto& b) {
                   return a.second < b.second;
                 })->first;
  return static_cast<int>(subtitles_.size()) - 1;
}

void SubtitleMerger::finish(double end_seconds) {
  if (open_) subtitles_.back().end = std::min(subtitles_.back().end, end_seconds);
  close();
}

void SubtitleMerger::close() {
  open_ = false;
  gap_ = 0;
  readings_.clear();
}

}  // namespace foonkb::video
