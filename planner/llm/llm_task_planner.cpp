#include "planner/llm/llm_task_planner.h"

#include <utility>

#include "src/model/error.h"

namespace foonkb::llm {

LlmTaskPlanner::LlmTaskPlanner(ChatSettings chat, LlmPlannerSettings settings)
    : client_(std::move(chat)), settings_(std::move(settings)) {}

task::PlannerOutcome LlmTaskPlanner::plan(const task::World& world, const task::Targets& targets) {
  task::PlannerOutcome outcome;
  outcome.planner = name();
  outcome.model = client_.settings().model;
  LlmPlanner planner(client_, world, targets, settings_);
  LlmPlanResult result;
  try {
    result = planner.plan();
  } catch (const Error& error) {
    if (error.kind() != ErrorKind::Failed) throw;
    // An HTTP error or a timeout: no plan, but the rounds until then are worth keeping.
    outcome.status = task::OutcomeStatus::EndpointFailed;
    outcome.failure = error.what();
    outcome.transcript = planner.transcript();
    return outcome;
  }
  const LlmPlanReport& report = result.report;
  outcome.status = report.solved ? task::OutcomeStatus::Solved : task::OutcomeStatus::LimitReached;
  outcome.plan = std::move(result.plan);
  outcome.failure = report.failure;
  outcome.transcript = std::move(result.transcript);
  outcome.rounds = report.rounds > 0 ? static_cast<size_t>(report.rounds - 1) : 0;
  size_t failed_rounds = 0;
  for (const RoundReport& round : report.per_round) {
    if (round.verdict != RoundVerdict::Accepted) ++failed_rounds;
    outcome.notes.push_back(round_line(round));
  }
  if (report.solved) outcome.repaired = failed_rounds;
  if (report.repaired)
    outcome.notes.push_back("repair: the offline planner added " + std::to_string(report.repaired_steps) +
                            " steps after the LLM's " + std::to_string(report.llm_steps));
  return outcome;
}

std::string round_line(const RoundReport& round) {
  std::string line = "round " + std::to_string(round.round) + ": " + verdict_text(round.verdict);
  if (round.verdict != RoundVerdict::MalformedReply) {
    line += " (" + std::to_string(round.steps_accepted) + " of " + std::to_string(round.steps_proposed) + " steps held";
    if (round.steps_ignored) line += ", " + std::to_string(round.steps_ignored) + " after the last scene dropped";
    line += ")";
  }
  for (size_t i = 0; i < round.failures.size(); ++i) line += (i ? "; " : ": ") + round.failures[i];
  return line;
}

}  // namespace foonkb::llm
