// LlmPlanner: the paper's loop. The LLM proposes the actions for a recipe's scenes; every reply is
// parsed and checked against the reply schema, then each step is checked by the FOON validator
// from the state the accepted steps reached. A malformed reply, a failed step or targets left
// unmet is a failed round: the reason goes back to the LLM as feedback and it re-plans from the
// failed step (the steps before it are kept). After max_rounds failed rounds the offline planner
// repairs the rest of the plan from where the accepted steps left the kitchen, unless repair is
// off. In the per-scene mode each scene has a conversation and max_rounds of its own. The result carries the plan, a report and the whole transcript (prompts, replies,
// verdicts; never the API key). Network failures are not rounds: they throw Error(Failed), and
// transcript() keeps what happened until then.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/llm/chat_client.h"
#include "planner/task/offline_planner.h"
#include "planner/task/plan.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::llm {

struct LlmPlannerSettings {
  int max_rounds = 5;  // LLM replies at most, the first included (per scene, with per_scene)
  // The paper's per-scene mode: one conversation per scene, about that scene alone, from where the
  // scenes before it left the kitchen; steps a reply gives past its scene are dropped. Otherwise
  // one conversation for the whole recipe.
  bool per_scene = false;
  bool repair = true;  // after max_rounds failed rounds, the offline planner finishes the plan
  task::PlannerSettings offline;
};

// What became of one round's reply.
enum class RoundVerdict {
  Accepted,        // every step held and the targets are reached
  MalformedReply,  // not JSON, or not in the reply schema
  StepFailed,      // a step did not hold
  TargetsUnmet,    // every step held, but a scene's targets are not reached
};
// "accepted", "malformed reply", "step failed", "targets unmet": as in transcripts and printouts.
const char* verdict_text(RoundVerdict verdict);

struct RoundReport {
  int round = 0;                   // 1-based
  RoundVerdict verdict = RoundVerdict::Accepted;
  size_t steps_proposed = 0;       // in this reply
  size_t steps_accepted = 0;       // of them, those that held
  size_t steps_ignored = 0;        // of them, those after the last scene was reached (dropped)
  std::vector<std::string> failures;  // what was wrong, one line each (empty when accepted)
  // The failure's kind: the validator's name for a failed step ("precondition", "unknown name",
  // ...), else the verdict ("malformed reply", "targets unmet"); empty when accepted.
  std::string cause;
};

struct LlmPlanReport {
  bool solved = false;  // the plan holds and reaches every scene's targets
  int rounds = 0;
  std::vector<RoundReport> per_round;
  size_t llm_steps = 0;       // steps of the plan that came from the LLM
  bool repaired = false;      // the offline planner finished the plan
  size_t repaired_steps = 0;
  std::string failure;        // why not solved
};

struct LlmPlanResult {
  task::Plan plan;            // the accepted steps (plus the repair), with their scenes
  LlmPlanReport report;
  nlohmann::json transcript;  // format "foonkb-llm-transcript/1"
};

class LlmPlanner {
 public:
  // The world and targets must outlive the planner. Compiling the targets may throw
  // Error(BadInput) (a target naming a thing the kitchen lacks).
  LlmPlanner(ChatClient& client, const task::World& world, const task::Targets& targets,
             LlmPlannerSettings settings = {});

  LlmPlanResult plan();
  // The transcript of the last plan(); after plan() threw, the rounds before the failure and the
  // failed request with its error, so a caller can still save it.
  const nlohmann::json& transcript() const { return transcript_; }

 private:
  ChatClient* client_;
  const task::World* world_;
  const task::Targets* targets_;
  LlmPlannerSettings settings_;
  task::OfflinePlanner offline_;
  nlohmann::json transcript_;
};

}  // namespace foonkb::llm
