// FrameSampler: streams a video through OpenCV's VideoCapture (FFmpeg backend) and hands out the
// frames at a fixed sampling rate. Every frame is grabbed (decoded) exactly once and only sampled
// frames are retrieved (converted to BGR), so memory stays constant whatever the video's length.
#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/videoio.hpp>
#include <string>

namespace foonkb::video {

struct VideoInfo {
  std::string path;
  double fps = 0;             // frames per second from the container
  int64_t announced_frames = 0;  // frame count from the container header (may be approximate)
  int width = 0, height = 0;
  double announced_duration() const { return fps > 0 ? static_cast<double>(announced_frames) / fps : 0; }
};

class FrameSampler {
 public:
  // Opens `file`; Error(NotFound) when missing, Error(BadInput) when it is not a readable video.
  FrameSampler(const std::filesystem::path& file, double samples_per_second);

  const VideoInfo& info() const { return info_; }
  double step() const { return 1.0 / rate_; }  // seconds between samples

  // The next sampled frame (BGR) with its frame index and time; false at the end of the stream.
  bool next(cv::Mat& frame, int64_t& index, double& seconds);

  int64_t frames_decoded() const { return decoded_; }
  // Time covered by the frames decoded so far (the real duration once next() returned false).
  double decoded_duration() const { return static_cast<double>(decoded_) / info_.fps; }

 private:
  cv::VideoCapture capture_;
  VideoInfo info_;
  double rate_;
  int64_t decoded_ = 0;      // frames grabbed so far
  int64_t samples_ = 0;      // samples handed out so far
};

}  // namespace foonkb::video
