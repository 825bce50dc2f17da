#include "planner/llm/llm_planner.h"

#include <variant>

#include "planner/llm/plan_prompt.h"
#include "planner/llm/plan_reply.h"
#include "planner/llm/reply_schemas.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "src/model/text.h"

namespace foonkb::llm {

using nlohmann::json;

namespace {

// A step whose argument count does not fit its motion, as a validator failure so the feedback
// reads like every other step failure.
std::optional<task::StepFailure> argument_count_failure(const task::PlanStep& step, size_t index,
                                                        const task::MotionLibrary& library) {
  const task::Motion* motion = library.find_motion(step.motion);
  if (!motion || step.arguments.size() == motion->variables.size()) return std::nullopt;
  std::string names;
  for (const task::Variable& variable : motion->variables) names += (names.empty() ? "" : ", ") + variable.name;
  return task::StepFailure{index,
                           task::FailureKind::BadArguments,
                           motion->name,
                           step.arguments,
                           {},
                           motion->name + " takes " + std::to_string(motion->variables.size()) + " arguments (" +
                               names + "), got " + std::to_string(step.arguments.size())};
}

json messages_json(const std::vector<ChatMessage>& messages, size_t from) {
  json result = json::array();
  for (size_t m = from; m < messages.size(); ++m) {
    json parts = json::array();
    for (const ContentPart& part : messages[m].parts)
      parts.push_back(part.kind == ContentPart::Kind::Text ? json{{"text", part.value}} : json{{"image_url", part.value}});
    result.push_back({{"role", messages[m].role}, {"content", std::move(parts)}});
  }
  return result;
}

}  // namespace

const char* verdict_text(RoundVerdict verdict) {
  switch (verdict) {
    case RoundVerdict::Accepted: return "accepted";
    case RoundVerdict::MalformedReply: return "malformed reply";
    case RoundVerdict::StepFailed: return "step failed";
    case RoundVerdict::TargetsUnmet: return "targets unmet";
  }
  return "unknown";
}

LlmPlanner::LlmPlanner(ChatClient& client, const task::World& world, const task::Targets& targets,
                       LlmPlannerSettings settings)
    : client_(&client),
      world_(&world),
      targets_(&targets),
      settings_(settings),
      offline_(world, targets, settings.offline) {}

LlmPlanResult LlmPlanner::plan() {
  const task::Validator validator(*world_);
  const task::MotionLibrary& library = world_->library();
  const size_t scene_count = targets_->scenes.size();
  auto advance = [&](const task::WorldState& state, size_t scene) {
    while (scene < scene_count && offline_.satisfied(state, scene)) ++scene;
    return scene;
  };

  const json schema_for_model = response_format_schema(schemas::llm_plan_reply);
  ChatRequest request;
  request.reply_format = ReplyFormat{"plan_reply", schema_for_model, true};

  LlmPlanResult result;
  result.plan.recipe = targets_->recipe;
  LlmPlanReport& report = result.report;
  transcript_ = {{"format", "foonkb-llm-transcript/1"},
                 {"recipe", targets_->recipe},
                 {"targets", targets_->file},
                 {"environment", world_->environment().file},
                 {"motion_library", library.file()},
                 {"client", client_->settings().describe()},
                 {"endpoint", client_->endpoint()},
                 {"planner", {{"max_rounds", settings_.max_rounds}, {"repair", settings_.repair},
                              {"mode", settings_.per_scene ? "scene" : "recipe"}}},
                 {"response_format", client_->request_body(ChatRequest{{}, request.reply_format})["response_format"]},
                 {"rounds", json::array()},
                 {"repair", nullptr}};
  auto record_result = [&] {
    transcript_["result"] = {{"solved", report.solved},
                             {"rounds", report.rounds},
                             {"steps", result.plan.steps.size()},
                             {"llm_steps", report.llm_steps},
                             {"repaired", report.repaired},
                             {"repaired_steps", report.repaired_steps},
                             {"failure", report.failure}};
  };
  task::WorldState state = world_->initial_state();
  size_t next_scene = advance(state, 0);  // 0-based: the first scene whose targets are not reached yet
  size_t conversation_scene = next_scene;  // per scene: the scene the conversation is about
  size_t first_new_message = 0;
  int conversation_rounds = 0;
  auto start_conversation = [&] {
    const PlanPrompt prompt = settings_.per_scene
                                  ? scene_prompt(*world_, state, *targets_, next_scene, schema_for_model)
                                  : plan_prompt(*world_, *targets_, schema_for_model);
    request.messages = {ChatMessage::system(prompt.system), ChatMessage::user(prompt.user)};
    first_new_message = 0;
    conversation_rounds = 0;
    conversation_scene = next_scene;
  };
  if (next_scene < scene_count) start_conversation();
  // Past the conversation's scene: the scenes it is about are reached.
  auto conversation_done = [&] { return next_scene >= scene_count || (settings_.per_scene && next_scene > conversation_scene); };

  for (int round = 1; conversation_rounds < settings_.max_rounds && next_scene < scene_count; ++round) {
    ++conversation_rounds;
    ChatReply reply;
    try {
      reply = client_->complete(request);
    } catch (const Error& error) {
      // The rounds so far stay in the transcript, with the request that failed.
      transcript_["rounds"].push_back(
          {{"round", round}, {"messages", messages_json(request.messages, first_new_message)}, {"error", error.what()}});
      report.llm_steps = result.plan.steps.size();
      report.failure = error.what();
      record_result();
      throw;
    }
    RoundReport round_report;
    round_report.round = round;
    std::string feedback;
    auto parsed = parse_plan_reply(reply.content, library);
    if (auto* problem = std::get_if<std::string>(&parsed)) {
      round_report.verdict = RoundVerdict::MalformedReply;
      round_report.cause = verdict_text(round_report.verdict);
      round_report.failures = {*problem};
      feedback = "Your reply could not be used: " + *problem +
                 ". Answer with one JSON object that follows the reply schema and nothing else. ";
      feedback += result.plan.steps.empty()
                      ? "Give the plan from step 1."
                      : "Steps 1 to " + std::to_string(result.plan.steps.size()) +
                            " of the plan hold; give the steps from step " +
                            std::to_string(result.plan.steps.size() + 1) + " on.";
    } else {
      auto& steps = std::get<std::vector<task::PlanStep>>(parsed);
      round_report.steps_proposed = steps.size();
      std::optional<task::StepFailure> failure;
      for (task::PlanStep& step : steps) {
        // Steps after the last scene (or the conversation's scene) is reached could only undo
        // targets, or belong to the next conversation; they are dropped.
        if (conversation_done()) {
          ++round_report.steps_ignored;
          continue;
        }
        const size_t index = result.plan.steps.size();
        failure = argument_count_failure(step, index, library);
        if (failure) break;
        auto resolved = validator.resolve(step, index);
        if (auto* step_failure = std::get_if<task::StepFailure>(&resolved)) {
          failure = std::move(*step_failure);
          break;
        }
        failure = validator.step(state, std::get<task::Action>(resolved), index);
        if (failure) break;
        task::PlanStep accepted = validator.to_step(std::get<task::Action>(resolved));
        accepted.scene = static_cast<int>(next_scene + 1);
        result.plan.steps.push_back(std::move(accepted));
        ++round_report.steps_accepted;
        next_scene = advance(state, next_scene);
      }
      const std::string kitchen = "\n\nThe kitchen after the steps that hold:\n" + describe_kitchen(*world_, state);
      if (failure) {
        round_report.verdict = RoundVerdict::StepFailed;
        round_report.cause = task::failure_kind_name(failure->kind);
        if (failure->mismatches.empty()) round_report.failures = {failure->message};
        for (const task::Mismatch& mismatch : failure->mismatches) round_report.failures.push_back(mismatch.text);
        feedback = task::feedback_text(*failure) + kitchen;
      } else if (!conversation_done()) {
        round_report.verdict = RoundVerdict::TargetsUnmet;
        round_report.cause = verdict_text(round_report.verdict);
        const task::TargetScene& scene = targets_->scenes[next_scene];
        round_report.failures = offline_.unmet(state, next_scene);
        feedback = "All " + std::to_string(result.plan.steps.size()) + " steps so far hold, but scene " +
                   std::to_string(next_scene + 1) + (scene.description.empty() ? "" : " (" + scene.description + ")") +
                   " is not reached: " + join(round_report.failures, "; ") +
                   ". Give the further steps, from step " + std::to_string(result.plan.steps.size() + 1) +
                   " on, that reach it" + (settings_.per_scene ? "." : " and the scenes after it.") + kitchen;
      } else {
        round_report.verdict = RoundVerdict::Accepted;
      }
    }

    transcript_["rounds"].push_back({{"round", round},
                      {"messages", messages_json(request.messages, first_new_message)},
                      {"reply", reply.content},
                      {"finish_reason", reply.finish_reason},
                      {"http_attempts", reply.attempts},
                      {"verdict", verdict_text(round_report.verdict)},
                      {"cause", round_report.cause},
                      {"failures", round_report.failures},
                      {"steps_proposed", round_report.steps_proposed},
                      {"steps_accepted", round_report.steps_accepted},
                      {"steps_ignored", round_report.steps_ignored},
                      {"plan_steps_after", result.plan.steps.size()},
                      {"feedback", feedback.empty() ? json(nullptr) : json(feedback)}});
    if (settings_.per_scene) transcript_["rounds"].back()["scene"] = conversation_scene + 1;
    report.per_round.push_back(std::move(round_report));
    report.rounds = round;
    if (settings_.per_scene && conversation_done()) {
      if (next_scene < scene_count) start_conversation();
      continue;
    }
    first_new_message = request.messages.size() + 1;  // the next round records the feedback, not this reply again
    request.messages.push_back(ChatMessage::assistant(bounded_echo(reply.content, client_->settings().max_echo_bytes)));
    request.messages.push_back(ChatMessage::user(feedback));
  }
  report.llm_steps = result.plan.steps.size();
  report.solved = next_scene >= scene_count;

  if (!report.solved && settings_.repair) {
    task::PlanResult repaired = offline_.plan(state, next_scene);
    transcript_["repair"] = {{"from_step", result.plan.steps.size() + 1},
              {"from_scene", next_scene + 1},
              {"solved", repaired.solved()},
              {"steps", repaired.plan.steps.size()},
              {"reason", repaired.reason}};
    if (repaired.solved()) {
      for (task::PlanStep& step : repaired.plan.steps) result.plan.steps.push_back(std::move(step));
      report.repaired = true;
      report.repaired_steps = repaired.plan.steps.size();
      report.solved = true;
    } else {
      report.failure = "the LLM gave no valid plan in " + std::to_string(report.rounds) +
                       " rounds and the offline repair failed: " + repaired.reason;
    }
  } else if (!report.solved) {
    std::string last = report.per_round.empty() || report.per_round.back().failures.empty()
                           ? "no rounds were allowed"
                           : report.per_round.back().failures.front();
    report.failure = "no valid plan after " + std::to_string(report.rounds) + " rounds (repair off); last: " + last;
  }

  record_result();
  result.transcript = transcript_;
  return result;
}

}  // namespace foonkb::llm
