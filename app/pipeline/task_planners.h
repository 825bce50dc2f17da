// The task planners by name: the one place that knows which TaskPlanner "offline" and "llm" are.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "planner/llm/chat_client.h"
#include "planner/llm/llm_planner.h"
#include "planner/task/offline_planner.h"
#include "planner/task/task_planner.h"

namespace foonkb::pipeline {

struct TaskPlannerSettings {
  task::PlannerSettings offline;  // the offline search, also the LLM planner's repair
  // llm: the endpoint as given; the caller fills what is missing from the environment
  // (ChatSettings::fill_from_environment), the library reads no variables.
  llm::ChatSettings chat;
  int max_rounds = llm::LlmPlannerSettings{}.max_rounds;  // llm: replies at most before the repair
  bool repair = true;                                       // llm: the offline search finishes the plan
  bool per_scene = false;  // llm: one conversation per scene (the paper's per-scene mode), else one per recipe
};

// "offline", "llm".
const std::vector<std::string_view>& task_planner_names();

// Throws Error(Usage) for a name not in task_planner_names(), naming them, and for an LLM planner
// whose chat settings lack the URL or the model.
std::unique_ptr<task::TaskPlanner> make_task_planner(std::string_view name, const TaskPlannerSettings& settings);

}  // namespace foonkb::pipeline
