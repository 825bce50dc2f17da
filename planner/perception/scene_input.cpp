#include "planner/perception/scene_input.h"

namespace foonkb::perception {

void from_json(const nlohmann::json& json, SceneInput& scene) {
  scene.index = json.at("index").get<int>();
  scene.start = json.at("start").get<double>();
  scene.end = json.at("end").get<double>();
  scene.subtitle = json.at("subtitle").get<std::string>();
  scene.relevant = json.at("relevant").get<bool>();
  scene.reason = json.value("reason", std::string());
  scene.actions = json.at("actions").get<std::vector<TermMatch>>();
  scene.objects = json.at("objects").get<std::vector<TermMatch>>();
  scene.grid = json.value("grid", std::string());
}

void from_json(const nlohmann::json& json, VideoInput& input) {
  input.video = json.at("video").at("path").get<std::string>();
  input.scenes = json.at("scenes").get<std::vector<SceneInput>>();
}

}  // namespace foonkb::perception
