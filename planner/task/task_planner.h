// TaskPlanner: what turns a world and a recipe's targets into a plan of robot actions. Planners sit
// behind this one interface:
//   offline - the A* search of this folder (offline_task_planner.h);
//   llm     - the LLM proposes, the validator checks, the offline search repairs (planner/llm).
// Whatever planned it, a plan is checked by the Validator before anyone uses it.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/task/plan.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::task {

enum class OutcomeStatus {
  Solved,          // the plan reaches every scene's targets
  Unreachable,     // no plan exists: proven
  LimitReached,    // the planner stopped at one of its settings, so that no plan exists is not proven
  EndpointFailed,  // the LLM endpoint failed (an HTTP error, a timeout); the transcript shows until when
};

// What a planner hands back: the plan and how it got there.
struct PlannerOutcome {
  OutcomeStatus status = OutcomeStatus::Solved;
  Plan plan;                      // used only when solved
  std::string planner;            // "offline", "llm"
  std::string model;              // the LLM model, empty for the offline planner
  size_t rounds = 0;              // re-planning rounds after failed checks
  size_t repaired = 0;            // failed checks that were repaired
  std::vector<std::string> notes;  // one line each: rounds, search figures
  std::string failure;            // why not solved, in words
  std::optional<nlohmann::json> transcript;  // the LLM conversation, to be saved beside the plan

  bool solved() const { return status == OutcomeStatus::Solved; }
};

class TaskPlanner {
 public:
  virtual ~TaskPlanner() = default;
  virtual const char* name() const = 0;
  // A plan from the world's initial state through every scene's targets, or the reason there is
  // none in the outcome. Throws Error for bad input (a target naming a thing the kitchen lacks).
  virtual PlannerOutcome plan(const World& world, const Targets& targets) = 0;
};

}  // namespace foonkb::task
