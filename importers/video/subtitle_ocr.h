// SubtitleOcr: reads the burned-in subtitle of a frame with Tesseract (C++ API, "eng" or "jpn").
// It looks for the subtitle band in the lower part of the frame, keeps only glyph pixels (white or
// yellow strokes enclosed by a dark outline, so any background colour works), and recognises that
// mask as one text block. A band whose mask has not changed since the previous call reuses the
// previous text instead of running Tesseract again.
// Tesseract runs several times faster single-threaded: OMP_THREAD_LIMIT=1 must be in the
// environment before the process starts (see app/cli/ingest_command.cpp).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <utility>

namespace foonkb::video {

struct OcrSettings {
  // Tesseract language: "eng", "jpn" (or "eng+jpn"), or "auto": the first subtitle band is read in
  // English and in Japanese and the language Tesseract is more confident in is kept.
  std::string language = "eng";
  double search_from = 0.62;     // the band is searched below this fraction of the frame height
  double min_confidence = 45;    // readings Tesseract is less sure of (0..100) count as no subtitle
  size_t min_glyphs = 3;         // fewer glyph-like components: no subtitle
};

// The glyph mask of a frame's subtitle band (255 = text) and where the band lies in the frame;
// an empty mask when no subtitle-like text is there.
struct SubtitleBand {
  cv::Rect area;
  cv::Mat mask;
  size_t glyphs = 0;
};
SubtitleBand find_subtitle_band(const cv::Mat& frame, const OcrSettings& settings);

class SubtitleOcr {
 public:
  // Error(Failed) when Tesseract or its language data cannot be loaded.
  explicit SubtitleOcr(OcrSettings settings);
  ~SubtitleOcr();
  SubtitleOcr(const SubtitleOcr&) = delete;
  SubtitleOcr& operator=(const SubtitleOcr&) = delete;

  // The subtitle text of a BGR frame, "" when there is none.
  std::string read(const cv::Mat& frame);

  // The language in use; "auto" until the first subtitle band decided it.
  const std::string& language() const { return language_; }
  size_t recognitions() const { return recognitions_; }  // Tesseract runs
  size_t reuses() const { return reuses_; }              // readings taken from the previous band

 private:
  struct Engine;
  // Recognises a prepared page; the text and Tesseract's mean confidence.
  std::pair<std::string, int> recognise(Engine& engine, const cv::Mat& page);
  OcrSettings settings_;
  std::string language_;
  std::unique_ptr<Engine> engine_, second_engine_;  // the second only while "auto" decides
  cv::Mat previous_mask_;
  cv::Rect previous_area_;
  std::string previous_text_;
  size_t recognitions_ = 0, reuses_ = 0;
};

}  // namespace foonkb::video
