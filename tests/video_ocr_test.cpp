#include <catch2/catch.hpp>

#include <map>

#include "src/model/text.h"
#include "importers/video/video_scenes.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;
using namespace foonkb::video;

namespace {

struct Score {
  size_t truth_tokens = 0, read_tokens = 0, matched = 0;
  double recall() const { return truth_tokens ? static_cast<double>(matched) / static_cast<double>(truth_tokens) : 0; }
  double precision() const { return read_tokens ? static_cast<double>(matched) / static_cast<double>(read_tokens) : 0; }
};

// Word-level (Japanese: character-level) scores: every subtitle read is paired with the ground-truth
// subtitle it overlaps most in time, and tokens are matched as multisets within each pair. Tokens
// of readings that overlap no true subtitle are all excess.
Score score(const std::vector<Subtitle>& read, const nlohmann::json& truth) {
  Score result;
  std::vector<std::map<std::u32string, size_t>> remaining;
  for (const auto& subtitle : truth["subtitles"]) {
    std::map<std::u32string, size_t> bag;
    for (const auto& token : tokens(subtitle["text"].get<std::string>())) ++bag[token], ++result.truth_tokens;
    remaining.push_back(bag);
  }
  for (const Subtitle& subtitle : read) {
    const auto words = tokens(subtitle.text);
    result.read_tokens += words.size();
    double best_overlap = 0;
    size_t best = 0;
    for (size_t i = 0; i < truth["subtitles"].size(); ++i) {
      const double overlap = std::min(subtitle.end, truth["subtitles"][i]["end"].get<double>()) -
                             std::max(subtitle.start, truth["subtitles"][i]["start"].get<double>());
      if (overlap > best_overlap) best_overlap = overlap, best = i;
    }
    if (best_overlap <= 0) continue;
    for (const auto& token : words)
      if (auto found = remaining[best].find(token); found != remaining[best].end() && found->second > 0)
        --found->second, ++result.matched;
  }
  return result;
}

VideoScenes read_video(const test::GeneratedVideo& video, const std::string& language) {
  PreprocessSettings settings;
  settings.ocr.language = language;
  return preprocess_video(video.video, settings, Lexicon::load(default_lexicon_path()));
}

}  // namespace

// Thresholds are what these videos measured with Debian 12's Tesseract 5.3 (eng: recall 0.957,
// precision 0.957, one word of 23 wrong; jpn: recall 0.943, precision 0.926, on white, yellow,
// noisy and near-white backgrounds) less a margin: eng may lose one more word, jpn three more characters.
TEST_CASE("OCR of burned-in English subtitles: word recall and precision") {
  const auto& video = test::generated_video("english");
  const VideoScenes scenes = read_video(video, "eng");
  const Score measured = score(scenes.subtitles, video.truth);
  INFO("recall " << measured.recall() << ", precision " << measured.precision());
  for (const auto& subtitle : scenes.subtitles) INFO(subtitle.start << ": " << subtitle.text);
  CHECK(scenes.subtitles.size() == video.truth["subtitles"].size());
  CHECK(measured.recall() >= 0.92);
  CHECK(measured.precision() >= 0.92);
  CHECK(scenes.subtitle_source == "ocr:eng");
  // Unchanged bands reuse the previous reading: Tesseract runs far fewer times than there are samples.
  CHECK(scenes.ocr_runs < scenes.samples / 2);
}

TEST_CASE("OCR of burned-in Japanese subtitles: character recall and precision") {
  const auto& video = test::generated_video("japanese");
  const VideoScenes scenes = read_video(video, "jpn");
  const Score measured = score(scenes.subtitles, video.truth);
  INFO("recall " << measured.recall() << ", precision " << measured.precision());
  CHECK(scenes.subtitles.size() == video.truth["subtitles"].size());
  CHECK(measured.recall() >= 0.88);
  CHECK(measured.precision() >= 0.88);
}

TEST_CASE("OCR language auto picks Japanese for a Japanese video") {
  const auto& video = test::generated_video("japanese");
  const VideoScenes scenes = read_video(video, "auto");
  CHECK(scenes.subtitle_source == "ocr:jpn");
  CHECK(score(scenes.subtitles, video.truth).recall() >= 0.88);
}

TEST_CASE("subtitle times from OCR are within one sampling step of the truth") {
  const auto& video = test::generated_video("english");
  const VideoScenes scenes = read_video(video, "eng");
  REQUIRE(scenes.subtitles.size() == video.truth["subtitles"].size());
  for (size_t i = 0; i < scenes.subtitles.size(); ++i) {
    CHECK(std::abs(scenes.subtitles[i].start - video.truth["subtitles"][i]["start"].get<double>()) <= scenes.sample_step + 1e-6);
    CHECK(std::abs(scenes.subtitles[i].end - video.truth["subtitles"][i]["end"].get<double>()) <= scenes.sample_step + 1e-6);
  }
}
