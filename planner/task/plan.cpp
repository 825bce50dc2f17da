#include "planner/task/plan.h"

#include <nlohmann/json.hpp>

#include "planner/task/json_input.h"
#include "planner/task/motion_library.h"
#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/input_text.h"
#include "src/model/text.h"

namespace foonkb::task {
namespace {

// Arguments in the motion's declared order; names the motion does not declare follow as given.
void order_arguments(PlanStep& step, const MotionLibrary& library) {
  const Motion* motion = library.find_motion(step.motion);
  if (!motion) return;
  std::vector<std::pair<std::string, std::string>> ordered;
  for (const Variable& variable : motion->variables)
    for (const auto& argument : step.arguments)
      if (argument.first == std::string_view(variable.name).substr(1)) ordered.push_back(argument);
  for (const auto& argument : step.arguments)
    if (motion->variable_index(argument.first) < 0) ordered.push_back(argument);
  step.arguments = std::move(ordered);
}

}  // namespace

const std::string* PlanStep::argument(std::string_view name) const {
  for (const auto& [key, value] : arguments)
    if (key == name) return &value;
  return nullptr;
}

Plan read_plan(const std::filesystem::path& file, const MotionLibrary& library) {
  const std::string text = read_file(file, "plan file");
  std::string_view start = trim(text);
  const bool json = !start.empty() && start.front() == '{';
  if (!json) require_clean_lines(text, file.string());
  Plan plan = json ? parse_plan_json(text, file.string(), library) : parse_plan_text(text, file.string(), library);
  // An empty, blank or CR-only file is no plan; "holds: 0 steps" would hide that.
  if (plan.steps.empty())
    throw Error(ErrorKind::BadInput, "the plan has no step (the file is empty or holds only comments)", {file.string()});
  return plan;
}

Plan parse_plan_json(std::string_view text, const std::string& file, const MotionLibrary& library) {
  const nlohmann::json document = parse_json(text, file);
  check_schema(document, schemas::plan, file);
  Plan plan;
  plan.recipe = document.value("recipe", "");
  for (const nlohmann::json& entry : document["steps"]) {
    PlanStep step;
    for (const auto& [key, value] : entry.items()) {
      if (key == "motion") step.motion = value.get<std::string>();
      else if (key == "scene") step.scene = value.get<int>();
      else step.arguments.emplace_back(key, value.get<std::string>());
    }
    order_arguments(step, library);
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

namespace {

// The number of a "# scene N..." comment (0: no known scene); a comment without one leaves `scene`.
int scene_marker(std::string_view rest, int scene, const std::string& file, int line_number) {
  constexpr int kLastScene = 1'000'000;
  size_t digits = 0;
  long value = 0;
  while (digits < rest.size() && rest[digits] >= '0' && rest[digits] <= '9') {
    value = value * 10 + (rest[digits] - '0');
    if (value > kLastScene)
      throw Error(ErrorKind::BadInput, "a scene number above " + std::to_string(kLastScene), Location{file, line_number});
    ++digits;
  }
  return digits == 0 ? scene : static_cast<int>(value);
}

}  // namespace

Plan parse_plan_text(std::string_view text, const std::string& file, const MotionLibrary& library) {
  Plan plan;
  int line_number = 0;
  int scene = 0;
  while (!text.empty()) {
    ++line_number;
    size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (size_t hash = line.find('#'); hash != std::string_view::npos) {
      std::string_view comment = trim(line.substr(hash + 1));
      // "# scene 3: ..." marks the scene of the steps that follow; "# recipe: x" names the recipe.
      if (comment.starts_with("scene ")) scene = scene_marker(comment.substr(6), scene, file, line_number);
      if (comment.starts_with("recipe: ")) plan.recipe = std::string(trim(comment.substr(8)));
      line = line.substr(0, hash);
    }
    line = trim(line);
    if (line.empty()) continue;
    std::vector<std::string> fields;
    while (true) {
      size_t bar = line.find('|');
      fields.emplace_back(trim(line.substr(0, bar)));
      if (bar == std::string_view::npos) break;
      line.remove_prefix(bar + 1);
    }
    for (size_t i = 0; i < fields.size(); ++i)
      if (fields[i].empty())
        throw Error(ErrorKind::BadInput, "field " + std::to_string(i + 1) + " is empty",
                    Location{file, line_number});
    PlanStep step{fields[0], {}, scene, line_number};
    const Motion* motion = library.find_motion(step.motion);
    if (motion && fields.size() - 1 != motion->variables.size()) {
      std::string names;
      for (const Variable& variable : motion->variables)
        names += (names.empty() ? "" : ", ") + variable.name.substr(1);
      throw Error(ErrorKind::BadInput,
                  motion->name + " takes " + std::to_string(motion->variables.size()) + " arguments (" + names +
                      "), got " + std::to_string(fields.size() - 1),
                  Location{file, line_number});
    }
    for (size_t i = 1; i < fields.size(); ++i)
      step.arguments.emplace_back(motion ? motion->variables[i - 1].name.substr(1) : "", fields[i]);
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

std::string plan_to_json(const Plan& plan, const MotionLibrary& library) {
  nlohmann::ordered_json document;
  if (!plan.recipe.empty()) document["recipe"] = plan.recipe;
  document["steps"] = nlohmann::ordered_json::array();
  for (PlanStep step : plan.steps) {
    order_arguments(step, library);
    nlohmann::ordered_json entry;
    entry["motion"] = step.motion;
    for (const auto& [key, value] : step.arguments) entry[key] = value;
    if (step.scene > 0) entry["scene"] = step.scene;
    document["steps"].push_back(std::move(entry));
  }
  return document.dump(2) + "\n";
}

std::string plan_to_text(const Plan& plan, const MotionLibrary& library) {
  std::string text;
  if (!plan.recipe.empty()) text += "# recipe: " + plan.recipe + "\n";
  int scene = 0;
  for (PlanStep step : plan.steps) {
    order_arguments(step, library);
    if (step.scene != scene) text += "# scene " + std::to_string(step.scene) + "\n";
    scene = step.scene;
    text += step.motion;
    for (const auto& argument : step.arguments) text += " | " + argument.second;
    text += "\n";
  }
  return text;
}

}  // namespace foonkb::task
