// video_bench: the video half of ingest on generated 720p 30 fps cooking videos with burned-in
// English subtitles (scripts/make_test_video), sampled at 2 fps. One line per figure:
//   decode       frames decoded per second (every frame grabbed, the sampled ones converted)
//   ocr          milliseconds of subtitle OCR per sampled frame, and per Tesseract run
//   preprocess   frames + OCR + merging + scenes + grids, as a multiple of the video's duration
//   memory       peak resident memory of one preprocessing run per video length (30, 60, 120 s):
//                frames are streamed, so it must stay flat as the video grows
// Usage: video_bench [FOLDER]   (the videos are rendered there once; default /tmp/foonkb_video_bench)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/measure.h"
#include "importers/video/frames.h"
#include "importers/video/single_thread_ocr.h"
#include "importers/video/subtitle_ocr.h"
#include "importers/video/video_scenes.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

constexpr double kSampleRate = 2;

// A cooking video of `seconds` (a multiple of 5): a title card, then cycles of cutting, cooking,
// a scene without subtitle, pouring and talk, on noisy backgrounds with moving shapes.
std::filesystem::path render_video(const std::filesystem::path& folder, int seconds) {
  const std::filesystem::path video = folder / ("cooking_720p_" + std::to_string(seconds) + "s.mp4");
  if (std::filesystem::exists(video)) return video;
  nlohmann::json scenes = nlohmann::json::array();
  scenes.push_back({{"duration", 5}, {"kind", "title"}, {"background", "0x203050"}, {"title", "Beef Bowl"},
                    {"relevant", false}});
  const std::vector<std::pair<std::string, std::string>> cycle = {
      {"Cut the onion into thin slices", "0x8a5a2b"}, {"Cook the beef in the frying pan", "0xd0d0c0"},
      {"", "0x306030"}, {"Pour the sauce over the rice", "0xf0f0f0"}, {"Thank you for watching", "0x705040"}};
  for (int at = 5, turn = 0; at < seconds; at += 5, ++turn) {
    const auto& [text, background] = cycle[static_cast<size_t>(turn) % cycle.size()];
    nlohmann::json scene = {{"duration", 5}, {"background", background}, {"noise", 15},
                            {"shapes", {{{"color", "orange"}, {"size", 120}, {"velocity", {150, 10}}}}}};
    if (!text.empty()) scene["subtitle"] = {{"text", text}, {"color", turn % 2 ? "yellow" : "white"}};
    scenes.push_back(scene);
  }
  const nlohmann::json spec = {{"language", "eng"}, {"width", 1280}, {"height", 720}, {"fps", 30},
                               {"subtitle_size", 48}, {"scenes", scenes}};
  const std::filesystem::path spec_file = folder / ("cooking_720p_" + std::to_string(seconds) + "s.spec.json");
  std::ofstream(spec_file) << spec.dump(1);
  const std::filesystem::path partial = folder / ("partial_" + std::to_string(getpid()) + ".mp4");
  const std::string command = "'" FOONKB_SOURCE_DIR "/scripts/make_test_video' '" + spec_file.string() + "' '" +
                              partial.string() + "'";
  std::fprintf(stderr, "rendering %s ...\n", video.c_str());
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "video_bench: cannot render: %s\n", command.c_str());
    std::exit(1);
  }
  std::filesystem::rename(partial, video);
  return video;
}

video::PreprocessSettings preprocess_settings(const std::filesystem::path& grids) {
  video::PreprocessSettings settings;
  settings.sample_rate = kSampleRate;
  settings.ocr.language = "eng";
  settings.grid_folder = grids;
  return settings;
}

void bench_decode(const std::filesystem::path& video) {
  video::FrameSampler sampler(video, kSampleRate);
  cv::Mat frame;
  int64_t index = 0;
  double at = 0;
  size_t samples = 0;
  const auto start = Clock::now();
  while (sampler.next(frame, index, at)) ++samples;
  const double wall = seconds_since(start);
  std::printf("decode: %lld frames (%zu sampled) in %.2f s: %.0f frames/s\n",
              static_cast<long long>(sampler.frames_decoded()), samples, wall,
              static_cast<double>(sampler.frames_decoded()) / wall);
}

void bench_ocr(const std::filesystem::path& video) {
  // The sampled frames are decoded first, so only the OCR is timed.
  video::FrameSampler sampler(video, kSampleRate);
  std::vector<cv::Mat> frames;
  cv::Mat frame;
  int64_t index = 0;
  double at = 0;
  while (sampler.next(frame, index, at)) frames.push_back(frame.clone());
  video::SubtitleOcr ocr(video::OcrSettings{});
  const auto start = Clock::now();
  for (const cv::Mat& sampled : frames) ocr.read(sampled);
  const double wall = seconds_since(start);
  std::printf("ocr: %.1f ms per sampled frame (%zu frames, %zu Tesseract runs at %.1f ms, %zu readings reused)\n",
              1000 * wall / static_cast<double>(frames.size()), frames.size(), ocr.recognitions(),
              ocr.recognitions() ? 1000 * wall / static_cast<double>(ocr.recognitions()) : 0.0, ocr.reuses());
}

void bench_preprocess(const std::filesystem::path& video, const std::filesystem::path& grids, const Lexicon& lexicon) {
  const double cpu_before = cpu_seconds();
  const auto start = Clock::now();
  const video::VideoScenes scenes = video::preprocess_video(video, preprocess_settings(grids), lexicon);
  const double wall = seconds_since(start), cpu = cpu_seconds() - cpu_before;
  std::printf("preprocess: %.1f s video in %.2f s wall (%.1fx real time), %.2f s cpu (%.1fx real time per core); "
              "%zu subtitles, %zu scenes, %zu OCR runs\n",
              scenes.duration, wall, scenes.duration / wall, cpu, scenes.duration / cpu, scenes.subtitles.size(),
              scenes.scenes.size(), scenes.ocr_runs);
}

// Peak resident memory of one preprocessing run, in a child process of its own. A forked child
// starts with its parent's resident pages, so this runs before the other figures grow the parent.
void bench_memory(const std::filesystem::path& video, int seconds, const std::filesystem::path& grids,
                  const Lexicon& lexicon) {
  std::fflush(stdout);
  const pid_t child = fork();
  if (child == 0) {
    video::preprocess_video(video, preprocess_settings(grids), lexicon);
    std::_Exit(0);
  }
  int status = 0;
  rusage usage{};
  if (child < 0 || wait4(child, &status, 0, &usage) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::printf("memory: %3d s video: the run failed\n", seconds);
    return;
  }
  std::printf("memory: %3d s video: peak %.1f MiB\n", seconds, static_cast<double>(usage.ru_maxrss) / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  video::restart_with_single_omp_thread();
  std::filesystem::path folder = "/tmp/foonkb_video_bench";
  CLI::App app("Video preprocessing speed, OCR accuracy and peak memory on rendered videos");
  app.add_option("folder", folder, "where the rendered videos and grids go");
  CLI11_PARSE(app, argc, argv);
  const std::filesystem::path grids = folder / "grids";
  std::filesystem::create_directories(grids);
  const Lexicon lexicon = Lexicon::load(default_lexicon_path());
  std::vector<std::pair<int, std::filesystem::path>> videos;
  for (int seconds : {30, 60, 120}) videos.emplace_back(seconds, render_video(folder, seconds));

  std::printf("memory: bench process before the runs: peak %.1f MiB\n", peak_mebibytes());
  for (const auto& [seconds, video] : videos) bench_memory(video, seconds, grids, lexicon);

  const std::filesystem::path& main_video = videos[1].second;  // 60 s, 30 fps, 1280x720
  std::printf("video: %s, 1280x720, 30 fps, sampled at %.0f fps\n", main_video.c_str(), kSampleRate);
  bench_decode(main_video);
  bench_ocr(main_video);
  bench_preprocess(main_video, grids, lexicon);
  return 0;
}
