#include "importers/video/video_scenes.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "src/model/error.h"

namespace foonkb::video {

namespace {

// Fraction of the picture above the subtitle band that changed since the previous sample, on a
// small copy (averaging away noise and compression artefacts); a pixel changed when any colour
// channel moved by more than 25 (a red shape on a green table has the same grey level).
class ActivityMeter {
 public:
  explicit ActivityMeter(double picture_height) : picture_height_(picture_height) {}
  double measure(const cv::Mat& frame) {
    const cv::Mat picture = frame(cv::Rect(0, 0, frame.cols, static_cast<int>(frame.rows * picture_height_)));
    cv::Mat small;
    cv::resize(picture, small, {160, static_cast<int>(160.0 * picture.rows / picture.cols)}, 0, 0, cv::INTER_AREA);
    double changed = 0;
    if (!previous_.empty()) {
      cv::Mat difference, channel_max;
      cv::absdiff(small, previous_, difference);
      cv::Mat flat = difference.reshape(1, static_cast<int>(difference.total()));
      cv::reduce(flat, channel_max, 1, cv::REDUCE_MAX);
      changed = static_cast<double>(cv::countNonZero(channel_max > 25)) / static_cast<double>(difference.total());
    }
    previous_ = small;
    return changed;
  }

 private:
  double picture_height_;
  cv::Mat previous_;
};

}  // namespace

VideoScenes preprocess_video(const std::filesystem::path& video, const PreprocessSettings& settings,
                             const Lexicon& lexicon, const std::function<void(const PreprocessProgress&)>& progress) {
  VideoScenes result;
  // Subtitle files are checked before any frame is decoded: a bad file fails fast.
  std::vector<Subtitle> cues;
  if (!settings.subtitle_file.empty()) {
    cues = read_subtitle_file(settings.subtitle_file);
    result.subtitle_source = settings.subtitle_file.string();
  } else {
    result.subtitle_source = "ocr:" + settings.ocr.language;
  }
  FrameSampler sampler(video, settings.sample_rate);
  result.video = sampler.info();
  result.sample_step = sampler.step();
  std::optional<SubtitleOcr> ocr;
  if (settings.subtitle_file.empty()) ocr.emplace(settings.ocr);
  SubtitleMerger merger(sampler.step(), settings.merge);

  const cv::Size tile = grid_tile_size({result.video.width, result.video.height}, settings.grid_long_side);
  std::vector<VideoScene> scenes;
  const auto on_scene = [&](SceneSpan&& span) {
    VideoScene scene;
    scene.index = static_cast<int>(scenes.size()) + 1;
    scene.start = span.start, scene.end = span.end;
    scene.subtitle_index = span.subtitle_index;
    scene.activity = span.activity;
    if (!settings.grid_folder.empty() && !span.key_frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "scene_%02d.jpg", scene.index);
      write_jpeg(settings.grid_folder / name, tile_grid(span.key_frames));
      scene.grid = name;
    }
    scenes.push_back(std::move(scene));
  };
  SceneSplitter splitter(sampler.step(), settings.scenes, on_scene);
  ActivityMeter activity(settings.ocr.search_from);

  PreprocessProgress report;
  report.frames_announced = result.video.announced_frames;
  cv::Mat frame, thumbnail;
  int64_t index = 0;
  double seconds = 0;
  while (sampler.next(frame, index, seconds)) {
    int subtitle_index = -1;
    if (ocr) {
      subtitle_index = merger.push(seconds, ocr->read(frame));
    } else if (const Subtitle* cue = cue_at(cues, seconds)) {
      subtitle_index = static_cast<int>(cue - cues.data());
    }
    cv::resize(frame, thumbnail, tile, 0, 0, cv::INTER_AREA);
    splitter.push(seconds, subtitle_index, activity.measure(frame), thumbnail);
    ++result.samples;
    if (progress) {
      report.frames_decoded = sampler.frames_decoded();
      report.samples = result.samples;
      report.subtitles = ocr ? merger.subtitles().size() : static_cast<size_t>(subtitle_index + 1);
      report.scenes = scenes.size();
      progress(report);
    }
  }
  result.frames_decoded = sampler.frames_decoded();
  result.duration = sampler.decoded_duration();
  if (result.samples == 0)
    throw Error(ErrorKind::BadInput, "no frame could be decoded: the file is corrupt or not a video", {video.string()});
  merger.finish(result.duration);
  splitter.finish(result.duration);
  if (ocr) {
    result.subtitles = merger.subtitles();
    result.ocr_runs = ocr->recognitions();
    result.subtitle_source = "ocr:" + ocr->language();
  } else {
    result.subtitles = cues;
  }

  const double announced = result.video.announced_duration();
  if (announced > 0 && result.duration + 1.0 < announced) {
    result.truncated = true;
    char text[160];
    std::snprintf(text, sizeof text, "the video ends after %.1f s of the %.1f s its header announces (truncated?)",
                  result.duration, announced);
    result.warnings.push_back(text);
  }
  if (result.subtitles.empty())
    result.warnings.push_back(ocr ? "no burned-in subtitle was found (OCR " + settings.ocr.language +
                                        "): only scenes without subtitle remain"
                                  : "the subtitle file has no cue");
  for (VideoScene& scene : scenes) {
    if (scene.subtitle_index >= 0) scene.subtitle = result.subtitles[static_cast<size_t>(scene.subtitle_index)].text;
    classify_scene(scene, lexicon, settings.scenes);
  }
  result.scenes = std::move(scenes);
  return result;
}

void to_json(nlohmann::json& json, const VideoScenes& scenes) {
  json = {{"video",
           {{"path", scenes.video.path},
            {"fps", scenes.video.fps},
            {"width", scenes.video.width},
            {"height", scenes.video.height},
            {"announced_frames", scenes.video.announced_frames}}},
          {"duration", scenes.duration},
          {"frames_decoded", scenes.frames_decoded},
          {"samples", scenes.samples},
          {"sample_step", scenes.sample_step},
          {"subtitle_source", scenes.subtitle_source},
          {"ocr_runs", scenes.ocr_runs},
          {"truncated", scenes.truncated},
          {"subtitles", scenes.subtitles},
          {"scenes", scenes.scenes},
          {"warnings", scenes.warnings}};
}

void from_json(const nlohmann::json& json, VideoScenes& scenes) {
  const nlohmann::json& video = json.at("video");
  scenes.video.path = video.at("path").get<std::string>();
  scenes.video.fps = video.at("fps").get<double>();
  scenes.video.width = video.at("width").get<int>();
  scenes.video.height = video.at("height").get<int>();
  scenes.video.announced_frames = video.value("announced_frames", int64_t{0});
  scenes.duration = json.at("duration").get<double>();
  scenes.frames_decoded = json.value("frames_decoded", int64_t{0});
  scenes.samples = json.value("samples", size_t{0});
  scenes.sample_step = json.at("sample_step").get<double>();
  scenes.subtitle_source = json.at("subtitle_source").get<std::string>();
  scenes.ocr_runs = json.value("ocr_runs", size_t{0});
  scenes.truncated = json.value("truncated", false);
  scenes.subtitles = json.at("subtitles").get<std::vector<Subtitle>>();
  scenes.scenes = json.at("scenes").get<std::vector<VideoScene>>();
  scenes.warnings = json.value("warnings", std::vector<std::string>{});
}

}  // namespace foonkb::video
