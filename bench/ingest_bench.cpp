// ingest_bench: the paper's measurements of the offline half of ingest, over every test video of
// the project that has hand-written truth (data/samples/gyudon and tests/support/video_*.spec.json,
// rendered by scripts/make_test_video), with subtitles read by OCR. One line per video and figure:
//   subtitles   word and character error rate of the OCR'd subtitles against the subtitle file
//               (edit distance over words, Japanese: over characters, / reference length)
//   relevance   precision and recall of the scenes judged relevant (truth: the spec's kinds)
//   targets     hand-written target states the offline estimator found, from OCR and from the
//               subtitle file, with the kitchen the spec names (default data/environments/dual_ur3e.json)
// and a line of totals per figure. Usage: ingest_bench [FOLDER]   (videos rendered there once)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "importers/video/single_thread_ocr.h"
#include "importers/video/video_scenes.h"
#include "planner/perception/kitchen_lexicon.h"
#include "planner/perception/lexicon_targets.h"
#include "planner/perception/target_accuracy.h"
#include "planner/task/grounding.h"
#include "planner/task/motion_library.h"
#include "src/model/text.h"

using namespace foonkb;

namespace {

struct TestVideo {
  std::string name;
  std::filesystem::path video, srt, kitchen;
  nlohmann::json truth;
};

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TestVideo render(const std::filesystem::path& folder, const std::string& name) {
  const std::filesystem::path spec = FOONKB_SOURCE_DIR "/tests/support/video_" + name + ".spec.json";
  const std::filesystem::path stem = folder / name;
  TestVideo video{name, stem.string() + ".mp4", stem.string() + ".srt", {}, {}};
  const std::filesystem::path truth = stem.string() + ".truth.json";
  if (!std::filesystem::exists(truth)) {
    const std::string command = "'" FOONKB_SOURCE_DIR "/scripts/make_test_video' '" + spec.string() + "' '" +
                                video.video.string() + "' --truth '" + truth.string() + "' --srt '" + video.srt.string() + "'";
    std::fprintf(stderr, "rendering %s ...\n", name.c_str());
    if (std::system(command.c_str()) != 0) throw std::runtime_error("cannot render " + spec.string());
  }
  video.truth = read_json(truth);
  video.kitchen = std::string(FOONKB_SOURCE_DIR "/") + read_json(spec).value("kitchen", "data/environments/dual_ur3e.json");
  return video;
}

struct Counts {
  size_t errors = 0, length = 0;
  double rate() const { return length ? static_cast<double>(errors) / static_cast<double>(length) : 0; }
  void add(const Counts& other) { errors += other.errors, length += other.length; }
};

// Each reference subtitle against the OCR text shown over the middle of its span (none: all
// deleted); the misread ones in `misread`.
std::pair<Counts, Counts> subtitle_errors(const video::VideoScenes& read, const nlohmann::json& truth,
                                          std::vector<std::string>& misread) {
  Counts words, characters;
  for (const nlohmann::json& reference : truth["subtitles"]) {
    const double middle = (reference["start"].get<double>() + reference["end"].get<double>()) / 2;
    std::string hypothesis;
    for (const video::Subtitle& subtitle : read.subtitles)
      if (subtitle.start <= middle && middle < subtitle.end) hypothesis = subtitle.text;
    const std::string text = reference["text"].get<std::string>();
    if (comparable(text) != comparable(hypothesis)) misread.push_back("'" + hypothesis + "' for '" + text + "'");
    const auto reference_tokens = tokens(text), hypothesis_tokens = tokens(hypothesis);
    // Word edit distance: tokens mapped to code points by their first index of appearance.
    std::vector<std::u32string> vocabulary;
    const auto encode = [&](const std::vector<std::u32string>& list) {
      std::u32string encoded;
      for (const auto& token : list) {
        auto found = std::find(vocabulary.begin(), vocabulary.end(), token);
        if (found == vocabulary.end()) found = vocabulary.insert(vocabulary.end(), token);
        encoded.push_back(static_cast<char32_t>(0xE000 + (found - vocabulary.begin())));
      }
      return encoded;
    };
    const std::u32string a = encode(reference_tokens), b = encode(hypothesis_tokens);
    words.add({edit_distance(a, b), a.size()});
    std::u32string ref_chars, hyp_chars;
    for (char32_t c : comparable(text)) if (c != U' ') ref_chars.push_back(c);
    for (char32_t c : comparable(hypothesis)) if (c != U' ') hyp_chars.push_back(c);
    characters.add({edit_distance(ref_chars, hyp_chars), ref_chars.size()});
  }
  return {words, characters};
}

struct Relevance {
  size_t true_positive = 0, false_positive = 0, false_negative = 0;
  double precision() const { return true_positive + false_positive ? double(true_positive) / double(true_positive + false_positive) : 1; }
  double recall() const { return true_positive + false_negative ? double(true_positive) / double(true_positive + false_negative) : 1; }
  void add(const Relevance& o) { true_positive += o.true_positive, false_positive += o.false_positive, false_negative += o.false_negative; }
};

// Each truth scene against the read scene over its middle.
Relevance relevance(const video::VideoScenes& read, const nlohmann::json& truth) {
  Relevance result;
  for (const nlohmann::json& scene : truth["scenes"]) {
    const double middle = (scene["start"].get<double>() + scene["end"].get<double>()) / 2;
    bool judged = false;
    for (const video::VideoScene& candidate : read.scenes)
      if (candidate.start <= middle && middle < candidate.end) judged = candidate.relevant;
    const bool relevant = scene["relevant"].get<bool>();
    if (judged && relevant) ++result.true_positive;
    if (judged && !relevant) ++result.false_positive;
    if (!judged && relevant) ++result.false_negative;
  }
  return result;
}

void add(perception::TargetAccuracy& total, const perception::TargetAccuracy& one) {
  total.expected += one.expected, total.found += one.found, total.extra += one.extra;
}

}  // namespace

int main(int argc, char** argv) {
  video::restart_with_single_omp_thread();
  std::filesystem::path folder = "/tmp/foonkb_ingest_bench";
  CLI::App app("Subtitle WER/CER, scene relevance and target-state accuracy over the project's test videos");
  app.add_option("folder", folder, "where the rendered videos go");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(folder);

  std::vector<TestVideo> videos;
  videos.push_back({"gyudon", FOONKB_SOURCE_DIR "/data/samples/gyudon.mp4", FOONKB_SOURCE_DIR "/data/samples/gyudon.srt",
                    FOONKB_SOURCE_DIR "/data/environments/dual_ur3e.json",
                    read_json(FOONKB_SOURCE_DIR "/data/samples/gyudon.truth.json")});
  for (const std::string name : {"english", "japanese", "miso_soup", "nikujaga", "mushroom_pasta"})
    videos.push_back(render(folder, name));

  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const auto grounding = task::GroundingMap::load(task::default_grounding_path(), library);
  const Lexicon words = Lexicon::load(default_lexicon_path());
  Counts all_words, all_characters;
  Relevance all_relevance;
  perception::TargetAccuracy all_ocr, all_file;
  for (const TestVideo& video : videos) {
    const auto environment = task::Environment::load(video.kitchen, library);
    const Lexicon lexicon = perception::kitchen_lexicon(words, grounding, environment);
    video::PreprocessSettings settings;
    settings.ocr.language = video.truth["language"].get<std::string>();
    const video::VideoScenes ocr = video::preprocess_video(video.video, settings, lexicon);
    settings.subtitle_file = video.srt;
    const video::VideoScenes file = video::preprocess_video(video.video, settings, lexicon);

    std::vector<std::string> misread;
    const auto [word_errors, character_errors] = subtitle_errors(ocr, video.truth, misread);
    all_words.add(word_errors), all_characters.add(character_errors);
    std::printf("subtitles  %-15s %s  WER %.3f (%zu/%zu)  CER %.3f (%zu/%zu)\n", video.name.c_str(),
                settings.ocr.language.c_str(), word_errors.rate(), word_errors.errors, word_errors.length,
                character_errors.rate(), character_errors.errors, character_errors.length);
    for (const std::string& reading : misread) std::printf("           read %s\n", reading.c_str());
    const Relevance judged = relevance(ocr, video.truth);
    all_relevance.add(judged);
    std::printf("relevance  %-15s precision %.3f  recall %.3f  (%zu scenes)\n", video.name.c_str(), judged.precision(),
                judged.recall(), video.truth["scenes"].size());
    if (video.truth["expected_targets"].empty()) continue;
    perception::TargetAccuracy by[2];
    for (int source = 0; source < 2; ++source) {
      const auto input = nlohmann::json(source ? file : ocr).get<perception::VideoInput>();
      const auto estimated = perception::LexiconTargetEstimator(lexicon, environment).estimate(input, video.name);
      by[source] = perception::target_accuracy(video.truth["expected_targets"], estimated.targets);
    }
    add(all_ocr, by[0]);
    add(all_file, by[1]);
    std::printf("targets    %-15s OCR %zu/%zu (%.0f %%, %zu extra)  subtitle file %zu/%zu (%.0f %%, %zu extra)\n",
                video.name.c_str(), by[0].found, by[0].expected, 100 * by[0].recall(), by[0].extra, by[1].found,
                by[1].expected, 100 * by[1].recall(), by[1].extra);
    for (const std::string& missed : by[0].missed) std::printf("           missed (OCR) %s\n", missed.c_str());
  }
  std::printf("subtitles  all             WER %.3f (%zu/%zu)  CER %.3f (%zu/%zu)\n", all_words.rate(), all_words.errors,
              all_words.length, all_characters.rate(), all_characters.errors, all_characters.length);
  std::printf("relevance  all             precision %.3f  recall %.3f\n", all_relevance.precision(), all_relevance.recall());
  std::printf("targets    all             OCR %zu/%zu (%.0f %%, %zu extra)  subtitle file %zu/%zu (%.0f %%, %zu extra)\n",
              all_ocr.found, all_ocr.expected, 100 * all_ocr.recall(), all_ocr.extra, all_file.found, all_file.expected,
              100 * all_file.recall(), all_file.extra);
  return 0;
}
