#include "planner/task/targets.h"

#include "planner/task/json_input.h"
#include "planner/task/motion_library.h"
#include "src/model/error.h"

namespace foonkb::task {

using nlohmann::json;

Targets Targets::load(const std::filesystem::path& file, const MotionLibrary& library) {
  const std::string name = file.string();
  return parse(parse_json(read_text_file(file), name), name, library);
}

Targets Targets::parse(const json& document, const std::string& file, const MotionLibrary& library) {
  check_schema(document, "targets", file);
  Targets targets;
  targets.file = file;
  targets.recipe = document["recipe"].get<std::string>();
  targets.title = document.value("title", "");
  targets.video = document.value("video", "");
  const json& scenes = document["scenes"];
  for (size_t i = 0; i < scenes.size(); ++i) {
    const json& entry = scenes[i];
    const std::string base = json_path("/scenes", i);
    TargetScene scene{entry.value("subtitle", ""), entry.value("description", ""), entry["start"].get<double>(),
                entry["end"].get<double>(), entry["relevant"].get<bool>(), {}};
    if (scene.end < scene.start) fail(file, json_path(base, "end"), "a scene cannot end before it starts");
    if (i > 0 && scene.start < targets.scenes.back().start)
      fail(file, json_path(base, "start"), "scenes must be in time order");
    for (size_t t = 0; t < entry["targets"].size(); ++t) {
      const json& item = entry["targets"][t];
      const std::string path = json_path(json_path(base, "targets"), t);
      TargetState target{item["object"].get<std::string>(), {}, {}};
      for (const char* key : {"place", "holding"})
        if (item.contains(key)) target.attributes.emplace_back(key, item[key].get<std::string>());
      if (item.contains("status")) {
        library.check_value("status", item["status"].get<std::string>(), file, json_path(path, "status"));
        target.attributes.emplace_back("status", item["status"].get<std::string>());
      }
      if (item.contains("attributes")) {
        for (const auto& [key, value] : item["attributes"].items()) {
          const std::string value_path = json_path(json_path(path, "attributes"), key);
          if (key == "status" && item.contains("status")) fail(file, value_path, "status is given twice");
          library.check_value(key, value.get<std::string>(), file, value_path);
          target.attributes.emplace_back(key, value.get<std::string>());
        }
      }
      if (item.contains("contents")) target.contents = item["contents"].get<std::vector<std::string>>();
      scene.targets.push_back(std::move(target));
    }
    targets.scenes.push_back(std::move(scene));
  }
  return targets;
}

json Targets::to_json() const {
  json document = {{"recipe", recipe}};
  if (!title.empty()) document["title"] = title;
  if (!video.empty()) document["video"] = video;
  json scene_list = json::array();
  for (const TargetScene& scene : scenes) {
    json entry = json::object();
    if (!scene.subtitle.empty()) entry["subtitle"] = scene.subtitle;
    if (!scene.description.empty()) entry["description"] = scene.description;
    entry["start"] = scene.start;
    entry["end"] = scene.end;
    entry["relevant"] = scene.relevant;
    json target_list = json::array();
    for (const TargetState& target : scene.targets) {
      json item = {{"object", target.object}};
      json extra = json::object();
      for (const auto& [key, value] : target.attributes) {
        if (key == "place" || key == "holding" || key == "status") item[key] = value;
        else extra[key] = value;
      }
      if (!extra.empty()) item["attributes"] = std::move(extra);
      if (target.contents) item["contents"] = *target.contents;
      target_list.push_back(std::move(item));
    }
    entry["targets"] = std::move(target_list);
    scene_list.push_back(std::move(entry));
  }
  document["scenes"] = std::move(scene_list);
  return document;
}

}  // namespace foonkb::task
