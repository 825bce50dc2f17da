#include "tests/support/video_fixtures.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>

#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

namespace foonkb::test {

namespace {

void sort_by_object(nlohmann::json& targets) {
  std::sort(targets.begin(), targets.end(), [](const auto& a, const auto& b) { return a["object"] < b["object"]; });
}

}  // namespace

nlohmann::json targets_by_scene(const nlohmann::json& targets_document) {
  nlohmann::json result = nlohmann::json::array();
  const nlohmann::json& scenes = targets_document.at("scenes");
  for (size_t i = 0; i < scenes.size(); ++i) {
    nlohmann::json list = scenes[i].value("targets", nlohmann::json::array());
    if (list.empty()) continue;
    sort_by_object(list);
    result.push_back({{"scene", i + 1}, {"targets", list}});
  }
  return result;
}

nlohmann::json sorted_expected_targets(const nlohmann::json& expected_targets) {
  nlohmann::json result = expected_targets;
  for (auto& scene : result) sort_by_object(scene["targets"]);
  return result;
}

const GeneratedVideo& generated_video(const std::string& name) {
  static std::map<std::string, GeneratedVideo> made;
  if (auto found = made.find(name); found != made.end()) return found->second;
  const std::filesystem::path script = source_file("scripts/make_test_video");
  const std::filesystem::path spec = source_file("tests/support/video_" + name + ".spec.json");
  // CTest runs every test case as its own process, several at once: the files are named after
  // the spec and script they come from, rendered under a private name and renamed into place, so
  // a video is rendered once per spec and a half-written one is never read.
  const std::string version = std::to_string(std::hash<std::string>{}(read_file(spec) + read_file(script)) % 1000000007);
  const std::string stem = scratch_path("video/generated/" + name + "-" + version).string();
  GeneratedVideo video{stem + ".mp4", stem + ".srt", stem + ".vtt", {}};
  const std::filesystem::path truth = stem + ".truth.json";
  if (!std::filesystem::exists(truth)) {
    const std::string partial = stem + ".partial" + std::to_string(getpid());
    const std::string command = "'" + script.string() + "' '" + spec.string() + "' '" + partial + ".mp4' --truth '" +
                                partial + ".truth.json' --srt '" + partial + ".srt' --vtt '" + partial + ".vtt'";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("cannot render test video: " + command);
    for (const char* extension : {".mp4", ".srt", ".vtt", ".truth.json"})  // the truth file last: it marks completion
      std::filesystem::rename(partial + extension, stem + extension);
  }
  video.truth = nlohmann::json::parse(read_file(truth));
  return made.emplace(name, std::move(video)).first->second;
}

}  // namespace foonkb::test
