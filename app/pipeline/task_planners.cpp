#include "app/pipeline/task_planners.h"

#include <string>

#include "planner/llm/llm_task_planner.h"
#include "planner/task/offline_task_planner.h"
#include "src/model/error.h"

namespace foonkb::pipeline {

const std::vector<std::string_view>& task_planner_names() {
  static const std::vector<std::string_view> names = {"offline", "llm"};
  return names;
}

std::unique_ptr<task::TaskPlanner> make_task_planner(std::string_view name, const TaskPlannerSettings& settings) {
  if (name == "offline") return std::make_unique<task::OfflineTaskPlanner>(settings.offline);
  if (name == "llm") {
    llm::LlmPlannerSettings llm;
    llm.max_rounds = settings.max_rounds;
    llm.repair = settings.repair;
    llm.per_scene = settings.per_scene;
    llm.offline = settings.offline;
    return std::make_unique<llm::LlmTaskPlanner>(settings.chat, llm);
  }
  std::string known;
  for (std::string_view known_name : task_planner_names()) (known += known.empty() ? "" : ", ") += known_name;
  throw Error(ErrorKind::Usage, "unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace foonkb::pipeline
