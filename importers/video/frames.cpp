#include "importers/video/frames.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "src/model/error.h"

namespace foonkb::video {

FrameSampler::FrameSampler(const std::filesystem::path& file, double samples_per_second)
    : rate_(samples_per_second) {
  const std::string name = file.string();
  if (!(samples_per_second > 0))
    throw Error(ErrorKind::Usage, "the sampling rate must be positive", {name, 0, "fps"});
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(file, ignored)) throw Error(ErrorKind::NotFound, "no such video file", {name});
  // FFmpeg logs its own reading errors to stderr ("error reading header"); the error below says what
  // failed and where, so FFmpeg stays quiet (AV_LOG_QUIET) unless the user set a level.
  // OpenCV reads the variable when it first sets FFmpeg up, at the first open.
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);
  if (!capture_.open(name, cv::CAP_FFMPEG) || !capture_.isOpened())
    throw Error(ErrorKind::BadInput, "not a video FFmpeg can read (unknown container or no video stream)", {name});
  info_.path = name;
  info_.fps = capture_.get(cv::CAP_PROP_FPS);
  info_.announced_frames = static_cast<int64_t>(capture_.get(cv::CAP_PROP_FRAME_COUNT));
  info_.width = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  info_.height = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (!(info_.fps > 0 && info_.fps < 1000) || info_.width <= 0 || info_.height <= 0)
    throw Error(ErrorKind::BadInput, "the video stream has no usable frame rate or size", {name});
  // Sampling faster than the video gives every frame once, not duplicates.
  rate_ = std::min(rate_, info_.fps);
}

bool FrameSampler::next(cv::Mat& frame, int64_t& index, double& seconds) {
  // Sample k is the frame nearest to time k / rate.
  const auto wanted = static_cast<int64_t>(std::llround(static_cast<double>(samples_) * info_.fps / rate_));
  while (decoded_ <= wanted) {
    if (!capture_.grab()) return false;
    ++decoded_;
  }
  if (!capture_.retrieve(frame) || frame.empty()) return false;
  index = decoded_ - 1;
  seconds = static_cast<double>(index) / info_.fps;
  ++samples_;
  return true;
}

}  // namespace foonkb::video
