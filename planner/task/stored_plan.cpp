#include "planner/task/stored_plan.h"

#include <filesystem>

#include "planner/task/motion_library.h"
#include "src/model/content_hash.h"
#include "src/model/error.h"

namespace foonkb::task {

std::string StoredPlan::origin() const { return "knowledge base recipe " + recipe; }

Targets StoredPlan::read_targets(const MotionLibrary& library) const {
  if (!targets.is_object())
    throw Error(ErrorKind::BadInput, "the stored plan keeps no targets", {origin()});
  return Targets::parse(targets, origin(), library);
}

Plan StoredPlan::read_plan(const MotionLibrary& library) const {
  return parse_plan_json(plan.dump(), origin(), library);
}

std::string kitchen_hash(const Environment& environment) { return content_hash(environment.to_json().dump()); }

std::string kitchen_name(const Environment& environment) {
  return environment.name.empty() ? std::filesystem::path(environment.file).stem().string() : environment.name;
}

void write_stored_plan(nlohmann::ordered_json& details, const StoredPlan& plan) {
  details["recipe"] = plan.recipe;
  details["planner"] = plan.planner;
  details["model"] = plan.model;
  details["time"] = plan.time;
  details["steps"] = plan.steps;
  details["kitchen"] = {{"name", plan.kitchen}, {"file", plan.kitchen_file}, {"hash", plan.kitchen_hash}};
  details["target_scenes"] = plan.targets;
  details["plan"] = plan.plan;
}

std::optional<StoredPlan> read_stored_plan(const Source& source) {
  if (source.details_json.empty()) return std::nullopt;
  const nlohmann::json details = nlohmann::json::parse(source.details_json, nullptr, false);
  if (!details.is_object() || !details.contains("plan") || !details["plan"].is_object()) return std::nullopt;
  StoredPlan plan;
  plan.recipe = source.name;
  plan.source_kind = source.kind;
  const auto text = [](const nlohmann::json& object, const char* key) {
    return object.is_object() && object.contains(key) && object[key].is_string() ? object[key].get<std::string>()
                                                                               : std::string();
  };
  const nlohmann::json kitchen = details.value("kitchen", nlohmann::json::object());
  plan.kitchen = text(kitchen, "name");
  plan.kitchen_file = text(kitchen, "file");
  plan.kitchen_hash = text(kitchen, "hash");
  plan.planner = text(details, "planner");
  plan.model = text(details, "model");
  plan.time = text(details, "time");
  plan.steps = details.value("steps", size_t{0});
  plan.targets = details.value("target_scenes", nlohmann::json());
  plan.plan = details["plan"];
  return plan;
}

}  // namespace foonkb::task
