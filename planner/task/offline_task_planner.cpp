#include "planner/task/offline_task_planner.h"

#include <string>
#include <utility>

namespace foonkb::task {

PlannerOutcome OfflineTaskPlanner::plan(const World& world, const Targets& targets) {
  PlanResult result = OfflinePlanner(world, targets, settings_).plan();
  PlannerOutcome outcome;
  outcome.planner = name();
  if (!result.solved()) {
    outcome.status = result.status == PlanStatus::LimitReached ? OutcomeStatus::LimitReached : OutcomeStatus::Unreachable;
    outcome.failure = std::move(result.reason);
    return outcome;
  }
  outcome.plan = std::move(result.plan);
  outcome.notes.push_back(std::to_string(result.expansions) + " states expanded");
  outcome.notes.push_back(result.status == PlanStatus::ProvenShortest
                              ? "shortest: proven, no plan has fewer steps"
                              : "shortest: not proven (the proof search limit was reached); no plan has fewer than " +
                                    std::to_string(result.fewest_possible) + " steps");
  return outcome;
}

}  // namespace foonkb::task
