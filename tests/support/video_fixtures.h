// Test videos rendered on demand by scripts/make_test_video from tests/support/video_<name>.spec.json
// (coloured scenes, moving shapes, noise, title cards, burned-in English or Japanese subtitles),
// once per test process, into the scratch folder, with their ground truth and .srt/.vtt files.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace foonkb::test {

struct GeneratedVideo {
  std::filesystem::path video, srt, vtt;
  nlohmann::json truth;  // subtitles with times, scenes with kind and relevance, expected targets
};

// Renders (first call) and returns the video of tests/support/video_<name>.spec.json.
const GeneratedVideo& generated_video(const std::string& name);

// Targets in the form the truth files' "expected_targets" have: {"scene": n (1-based), "targets":
// [...]} for every scene with targets, each list sorted by object, so that two can be compared.
nlohmann::json targets_by_scene(const nlohmann::json& targets_document);
nlohmann::json sorted_expected_targets(const nlohmann::json& expected_targets);

}  // namespace foonkb::test
