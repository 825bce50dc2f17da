#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>

#include "importers/video/video_scenes.h"
#include "src/model/error.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;
using namespace foonkb::video;

namespace {

const Lexicon& lexicon() {
  static const Lexicon loaded = Lexicon::load(default_lexicon_path());
  return loaded;
}

VideoScenes read_video(const std::filesystem::path& video, PreprocessSettings settings = {}) {
  return preprocess_video(video, settings, lexicon());
}

void check_scenes_match_truth(const VideoScenes& scenes, const nlohmann::json& truth) {
  REQUIRE(scenes.scenes.size() == truth["scenes"].size());
  for (size_t i = 0; i < scenes.scenes.size(); ++i) {
    const VideoScene& scene = scenes.scenes[i];
    const auto& expected = truth["scenes"][i];
    INFO("scene " << scene.index << " '" << scene.subtitle << "': " << scene.reason);
    CHECK(std::abs(scene.start - expected["start"].get<double>()) <= scenes.sample_step + 1e-6);
    CHECK(std::abs(scene.end - expected["end"].get<double>()) <= scenes.sample_step + 1e-6);
    CHECK(scene.relevant == expected["relevant"].get<bool>());
    CHECK(std::string(scene_kind_name(scene.kind)) == expected["kind"].get<std::string>());
  }
}

Error error_of(const std::filesystem::path& video) {
  try {
    read_video(video);
  } catch (const Error& error) {
    return error;
  }
  FAIL("no error for " << video);
  return Error(ErrorKind::Failed, "");
}

}  // namespace

TEST_CASE("scenes split at subtitle changes, within one sampling step of the truth, English and Japanese") {
  for (const std::string name : {"english", "japanese"}) {
    INFO(name);
    const auto& video = test::generated_video(name);
    PreprocessSettings settings;
    settings.ocr.language = name == "english" ? "eng" : "jpn";
    check_scenes_match_truth(read_video(video.video, settings), video.truth);
  }
}

TEST_CASE("title cards and talk are irrelevant, a cooking scene without subtitle is kept") {
  const auto& video = test::generated_video("english");
  PreprocessSettings settings;
  settings.ocr.language = "eng";
  const VideoScenes scenes = read_video(video.video, settings);
  REQUIRE(scenes.scenes.size() == 6);
  CHECK(scenes.scenes[0].kind == SceneKind::Title);
  CHECK_FALSE(scenes.scenes[0].relevant);
  CHECK(scenes.scenes[1].kind == SceneKind::Talk);
  CHECK_THAT(scenes.scenes[1].reason, Catch::Contains("no allowed action"));
  CHECK(scenes.scenes[2].actions.at(0).name == "Cut");
  CHECK(scenes.scenes[2].objects.at(0).name == "onion");
  CHECK(scenes.scenes[4].subtitle.empty());
  CHECK(scenes.scenes[4].relevant);
  CHECK_THAT(scenes.scenes[4].reason, Catch::Contains("moves"));
}

TEST_CASE("frames are streamed once at the sampling rate") {
  const auto& video = test::generated_video("english");
  PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  settings.sample_rate = 4;
  const VideoScenes scenes = read_video(video.video, settings);
  const double duration = video.truth["duration"].get<double>();
  CHECK(scenes.frames_decoded == static_cast<int64_t>(duration * 30));
  CHECK(scenes.duration == Approx(duration));
  CHECK(scenes.samples == static_cast<size_t>(duration * 4));
  CHECK(scenes.sample_step == 0.25);
  CHECK(scenes.ocr_runs == 0);
  CHECK(scenes.subtitle_source == video.srt.string());
}

TEST_CASE("a subtitle file gives the same scenes as OCR") {
  const auto& video = test::generated_video("japanese");
  for (const auto& file : {video.srt, video.vtt}) {
    PreprocessSettings settings;
    settings.subtitle_file = file;
    const VideoScenes scenes = read_video(video.video, settings);
    check_scenes_match_truth(scenes, video.truth);
    CHECK(scenes.subtitles.size() == video.truth["subtitles"].size());
    CHECK(scenes.scenes[2].subtitle == "玉ねぎを薄く切ります");
  }
}

TEST_CASE("each scene gets a 3x3 key-frame grid with its long side at most 1024 pixels") {
  const auto& video = test::generated_video("english");
  const auto folder = test::scratch_folder("video/grids");
  PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  settings.grid_folder = folder;
  const VideoScenes scenes = read_video(video.video, settings);
  REQUIRE(scenes.scenes.size() == video.truth["scenes"].size());
  for (const VideoScene& scene : scenes.scenes) {
    REQUIRE_FALSE(scene.grid.empty());
    const cv::Mat grid = cv::imread((folder / scene.grid).string());
    REQUIRE_FALSE(grid.empty());
    CHECK(std::max(grid.cols, grid.rows) <= 1024);
    CHECK(grid.cols == 3 * 341);
    CHECK(grid.rows == 3 * 192);
  }
  settings.grid_long_side = 600;
  const VideoScenes small = read_video(video.video, settings);
  CHECK(cv::imread((folder / small.scenes[0].grid).string()).cols <= 600);
}

TEST_CASE("the key-frame reservoir keeps a bounded, evenly spread set") {
  KeyFrameReservoir reservoir;
  for (int i = 0; i < 1000; ++i) reservoir.add(cv::Mat(1, 1, CV_32S, cv::Scalar(i)));
  const auto nine = reservoir.pick(9);
  REQUIRE(nine.size() == 9);
  std::vector<int> picked;
  for (const auto& frame : nine) picked.push_back(frame.at<int>(0, 0));
  INFO(Catch::Detail::stringify(picked));
  CHECK(picked.front() == 0);
  CHECK(picked.back() >= 800);  // spread over the whole span, not its start
  CHECK(std::is_sorted(picked.begin(), picked.end()));
  CHECK(std::adjacent_find(picked.begin(), picked.end()) == picked.end());
  for (size_t i = 1; i < picked.size(); ++i) CHECK(picked[i] - picked[i - 1] <= 200);
  KeyFrameReservoir few;
  few.add(cv::Mat(1, 1, CV_32S, cv::Scalar(7)));
  CHECK(few.pick(9).size() == 9);  // repeats when the scene is shorter than nine samples
}

TEST_CASE("scenes.json round-trips") {
  const auto& video = test::generated_video("english");
  PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  const VideoScenes scenes = read_video(video.video, settings);
  REQUIRE_FALSE(scenes.scenes.empty());
  const nlohmann::json written = scenes;
  const VideoScenes back = written.get<VideoScenes>();
  CHECK(nlohmann::json(back) == written);
  CHECK(back.scenes.size() == scenes.scenes.size());
}

TEST_CASE("a video without subtitles gives scenes and says why there is no subtitle") {
  const auto& video = test::generated_video("silent");
  PreprocessSettings settings;
  settings.ocr.language = "eng";
  const VideoScenes scenes = read_video(video.video, settings);
  CHECK(scenes.subtitles.empty());
  REQUIRE(scenes.warnings.size() == 1);
  CHECK_THAT(scenes.warnings[0], Catch::Contains("no burned-in subtitle was found"));
  REQUIRE(scenes.scenes.size() == 2);
  CHECK_FALSE(scenes.scenes[0].relevant);  // the title card
  CHECK(scenes.scenes[1].relevant);        // motion without subtitle
}

TEST_CASE("missing, non-video, corrupt and truncated files") {
  const auto folder = test::scratch_folder("video/bad_videos");
  CHECK(error_of(folder / "missing.mp4").kind() == ErrorKind::NotFound);

  test::write_file(folder / "notes.mp4", "this is a text file, not a video\n");
  const Error text = error_of(folder / "notes.mp4");
  CHECK(text.kind() == ErrorKind::BadInput);
  CHECK_THAT(text.what(), Catch::Contains("notes.mp4") && Catch::Contains("not a video"));

  // Random bytes after a valid header's first kilobyte: the container cannot be read.
  const auto& good = test::generated_video("english");
  const std::string bytes = test::read_file(good.video);
  std::string corrupt = bytes;
  for (size_t i = 64; i < corrupt.size(); ++i) corrupt[i] = static_cast<char>((i * 7919) & 0xFF);
  test::write_file(folder / "corrupt.mp4", corrupt);
  CHECK(error_of(folder / "corrupt.mp4").kind() == ErrorKind::BadInput);

  // The first 40% of a file: the frames that are there are read, and a warning says it ended early.
  test::write_file(folder / "truncated.mp4", bytes.substr(0, bytes.size() * 2 / 5));
  PreprocessSettings settings;
  settings.subtitle_file = good.srt;
  try {
    const VideoScenes scenes = read_video(folder / "truncated.mp4", settings);
    CHECK(scenes.duration < good.truth["duration"].get<double>());
    REQUIRE_FALSE(scenes.warnings.empty());
    CHECK_THAT(scenes.warnings[0], Catch::Contains("truncated"));
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);  // or refused outright, with a reason
    CHECK_THAT(error.what(), Catch::Contains("truncated.mp4"));
  }
}
