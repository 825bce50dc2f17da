#include "importers/video/key_frames.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "src/model/error.h"

namespace foonkb::video {

void KeyFrameReservoir::add(const cv::Mat& thumbnail) {
  if (seen_++ % stride_ != 0) return;
  kept_.push_back(thumbnail.clone());
  if (kept_.size() >= capacity_) thin_out();
}

void KeyFrameReservoir::add_all(const KeyFrameReservoir& later) {
  for (const cv::Mat& frame : later.kept_) {
    kept_.push_back(frame);
    if (kept_.size() >= capacity_) thin_out();
  }
  seen_ += later.seen_;
}

void KeyFrameReservoir::thin_out() {
  std::vector<cv::Mat> halved;
  for (size_t i = 0; i < kept_.size(); i += 2) halved.push_back(kept_[i]);
  kept_ = std::move(halved);
  stride_ *= 2;
}

std::vector<cv::Mat> KeyFrameReservoir::pick(size_t count) const {
  std::vector<cv::Mat> result;
  if (kept_.empty()) return result;
  for (size_t i = 0; i < count; ++i) {
    const double at = count == 1 ? 0 : static_cast<double>(i) * static_cast<double>(kept_.size() - 1) / static_cast<double>(count - 1);
    result.push_back(kept_[static_cast<size_t>(std::lround(at))]);
  }
  return result;
}

cv::Size grid_tile_size(cv::Size frame, int long_side) {
  const double scale = std::min(1.0, static_cast<double>(long_side) / (3.0 * std::max(frame.width, frame.height)));
  return {std::max(1, static_cast<int>(frame.width * scale)), std::max(1, static_cast<int>(frame.height * scale))};
}

cv::Mat tile_grid(const std::vector<cv::Mat>& frames) {
  if (frames.empty()) return {};
  const cv::Size tile = frames.front().size();
  cv::Mat grid(tile.height * 3, tile.width * 3, frames.front().type(), cv::Scalar::all(0));
  for (size_t i = 0; i < frames.size() && i < 9; ++i)
    frames[i].copyTo(grid(cv::Rect(static_cast<int>(i % 3) * tile.width, static_cast<int>(i / 3) * tile.height,
                                   tile.width, tile.height)));
  return grid;
}

void write_jpeg(const std::filesystem::path& file, const cv::Mat& image, int quality) {
  if (!cv::imwrite(file.string(), image, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw Error(ErrorKind::Failed, "cannot write JPEG", {file.string()});
}

}  // namespace foonkb::video
