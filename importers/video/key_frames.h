// Key frames of a scene: a reservoir that keeps an evenly spread subset of a scene's sampled
// frames in constant memory while the video streams past (when full it drops every other frame
// and keeps every second one from then on), and the 3x3 grid of nine of them that the LLM sees.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace foonkb::video {

class KeyFrameReservoir {
 public:
  KeyFrameReservoir() = default;
  explicit KeyFrameReservoir(size_t capacity) : capacity_(capacity) {}
  void add(const cv::Mat& thumbnail);                 // keeps its own copy when it keeps it
  void add_all(const KeyFrameReservoir& later);       // appends another span's frames
  // `count` frames spread evenly over the span (repeats when fewer were seen).
  std::vector<cv::Mat> pick(size_t count = 9) const;
  bool empty() const { return kept_.empty(); }

 private:
  void thin_out();
  size_t capacity_ = 18;
  size_t stride_ = 1, seen_ = 0;
  std::vector<cv::Mat> kept_;
};

// The size of one tile so that a 3x3 grid of them has its long side at most `long_side`.
cv::Size grid_tile_size(cv::Size frame, int long_side);
// Tiles nine (or fewer) equally sized frames 3x3, row by row.
cv::Mat tile_grid(const std::vector<cv::Mat>& frames);
// Writes a JPEG; Error(Failed) naming the file when it cannot.
void write_jpeg(const std::filesystem::path& file, const cv::Mat& image, int quality = 85);

}  // namespace foonkb::video
