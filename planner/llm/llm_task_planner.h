// LlmTaskPlanner: the LLM re-planning loop (llm_planner.h) as a TaskPlanner. Its notes give one
// line per round and what the offline repair added; its outcome carries the transcript, also when
// the endpoint failed part way.
#pragma once

#include <string>

#include "planner/llm/chat_client.h"
#include "planner/llm/llm_planner.h"
#include "planner/task/task_planner.h"

namespace foonkb::llm {

class LlmTaskPlanner final : public task::TaskPlanner {
 public:
  // Throws Error(Usage) when the chat settings lack the URL or the model.
  explicit LlmTaskPlanner(ChatSettings chat, LlmPlannerSettings settings = {});
  const char* name() const override { return "llm"; }
  task::PlannerOutcome plan(const task::World& world, const task::Targets& targets) override;

 private:
  ChatClient client_;
  LlmPlannerSettings settings_;
};

// "round 1: step failed (1 of 10 steps held): Left hand must hold frying pan".
std::string round_line(const RoundReport& round);

}  // namespace foonkb::llm
