// The LLM re-planning loop against the loopback OpenAI-compatible server (real HTTP on 127.0.0.1)
// with scripted replies. Gyudon replays a hand-written correct plan (tests/support/gyudon_plan.txt),
// so no test waits on offline planning of the long recipe; the offline repair runs on beef stir-fry.
#include <catch2/catch.hpp>

#include "planner/llm/llm_planner.h"
#include "planner/llm/reply_schemas.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/offline_planner.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "tests/support/files.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"

using namespace foonkb;
using foonkb::test::OpenAiTestServer;
using nlohmann::json;

namespace {

// The paper's kitchen and one recipe, loaded from the project's data files.
struct Kitchen : test::SampleKitchen {
  explicit Kitchen(const std::string& name) : targets(recipe(name)) {}
  task::Targets targets;
};

// A plan in the text form, its steps numbered with the scene each works towards: the first scene
// whose targets do not hold yet when the step runs (steps after the last scene keep the last).
task::Plan plan_from_text(const Kitchen& kitchen, const std::string& text, const std::string& file) {
  task::Plan plan = task::parse_plan_text(text, file, kitchen.library);
  const task::Validator validator(kitchen.world);
  const task::OfflinePlanner goals(kitchen.world, kitchen.targets);
  const size_t scenes = kitchen.targets.scenes.size();
  task::WorldState state = kitchen.world.initial_state();
  size_t scene = 0;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    while (scene < scenes && goals.satisfied(state, scene)) ++scene;
    plan.steps[i].scene = static_cast<int>(std::min(scene, scenes - 1) + 1);
    plan.steps[i].line = 0;
    auto resolved = validator.resolve(plan.steps[i], i);
    if (auto* action = std::get_if<task::Action>(&resolved)) validator.step(state, *action, i);
  }
  return plan;
}

struct Gyudon : Kitchen {
  Gyudon() : Kitchen("gyudon") {
    correct = plan_from_text(*this, test::read_file(test::source_file("tests/support/gyudon_plan.txt")),
                             "tests/support/gyudon_plan.txt");
  }
  task::Plan correct;  // what a perfect LLM would answer
};

const Gyudon& kitchen() {
  static const Gyudon instance;
  return instance;
}

// A short recipe for the tests that run the offline repair.
const Kitchen& stir_fry() {
  static const Kitchen instance("beef_stir_fry");
  return instance;
}

json step_json(const task::PlanStep& step) {
  json arguments = json::array();
  for (const auto& argument : step.arguments) arguments.push_back(argument.second);
  return {{"scene", step.scene}, {"motion", step.motion}, {"arguments", arguments}};
}

// A reply in the reply schema with the steps [from, to) of `plan`.
std::string reply_with(const std::vector<task::PlanStep>& steps, size_t from = 0, size_t to = SIZE_MAX) {
  json reply = {{"thoughts", "Scene by scene, freeing a hand before each pick."}, {"steps", json::array()}};
  for (size_t i = from; i < std::min(to, steps.size()); ++i) reply["steps"].push_back(step_json(steps[i]));
  return reply.dump();
}

llm::LlmPlanResult run(OpenAiTestServer& server, llm::LlmPlannerSettings planner_settings = {},
                       llm::ChatSettings chat_settings = {}, const Kitchen& in = kitchen()) {
  if (chat_settings.base_url.empty()) chat_settings = server.client_settings();
  llm::ChatClient client(chat_settings);
  llm::LlmPlanner planner(client, in.world, in.targets, planner_settings);
  return planner.plan();
}

// The whole plan holds from the kitchen's start and every scene's targets hold in turn.
void check_valid(const task::Plan& plan, const Kitchen& in = kitchen()) {
  task::Validator validator(in.world);
  task::ValidationResult validation = validator.validate(plan);
  REQUIRE(validation.ok());
  task::OfflinePlanner goals(in.world, in.targets);
  size_t scene = 0;
  task::WorldState state = in.world.initial_state();
  auto advance = [&] {
    while (scene < in.targets.scenes.size() && goals.satisfied(state, scene)) ++scene;
  };
  advance();
  for (const task::PlanStep& step : plan.steps) {
    auto resolved = validator.resolve(step, 0);
    REQUIRE(std::holds_alternative<task::Action>(resolved));
    REQUIRE_FALSE(validator.step(state, std::get<task::Action>(resolved), 0));
    advance();
  }
  CHECK(scene == in.targets.scenes.size());
}

std::string last_user_message(const json& body) {
  const json& messages = body["messages"];
  for (auto message = messages.rbegin(); message != messages.rend(); ++message)
    if ((*message)["role"] == "user") return (*message)["content"].get<std::string>();
  return "";
}

// The step index and the plan with that step's hand swapped, at the first step where the swap
// breaks that very step (the validator must then name the hand).
std::pair<size_t, std::vector<task::PlanStep>> wrong_hand(const task::Plan& plan) {
  task::Validator validator(kitchen().world);
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    std::vector<task::PlanStep> steps = plan.steps;
    for (auto& [name, value] : steps[i].arguments)
      if (name == "hand") value = value == "Left hand" ? "Right hand" : "Left hand";
    const task::ValidationResult validation = validator.validate(task::Plan{plan.recipe, steps});
    if (validation.failure && validation.failure->step == i) return {i, steps};
  }
  FAIL("no step where a swapped hand breaks the plan");
  return {};
}

}  // namespace

TEST_CASE("the gyudon fixture is a plan that holds and reaches every scene") {
  REQUIRE(kitchen().correct.steps.size() == 32);
  check_valid(kitchen().correct);
}

TEST_CASE("a correct reply is accepted in one round, and the request carries the schema") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(reply_with(kitchen().correct.steps)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.rounds == 1);
  CHECK_FALSE(result.report.repaired);
  CHECK(result.report.llm_steps == kitchen().correct.steps.size());
  REQUIRE(result.plan.steps.size() == kitchen().correct.steps.size());
  for (size_t i = 0; i < result.plan.steps.size(); ++i) {
    CHECK(result.plan.steps[i].motion == kitchen().correct.steps[i].motion);
    CHECK(result.plan.steps[i].arguments == kitchen().correct.steps[i].arguments);
    CHECK(result.plan.steps[i].scene == kitchen().correct.steps[i].scene);
  }
  check_valid(result.plan);

  auto requests = server.requests();
  REQUIRE(requests.size() == 1);
  json body = requests[0].json();
  CHECK(body["model"] == "test-model");
  REQUIRE(body["messages"].size() == 2);
  CHECK(body["messages"][0]["role"] == "system");
  std::string system = body["messages"][0]["content"];
  CHECK(system.find("FOON") != std::string::npos);
  CHECK(system.find("Think step by step") != std::string::npos);
  CHECK(system.find("Constraints") != std::string::npos);
  // The parts come from data/prompts/plan.json: role-play and the output format besides the rest.
  json prompt_file = json::parse(test::read_file(test::data_file("prompts/plan.json")));
  CHECK(system.find(prompt_file["system"]["role"].get<std::string>()) != std::string::npos);
  CHECK(system.find(prompt_file["system"]["output_format"].get<std::string>()) != std::string::npos);
  CHECK(system.find("5. " + prompt_file["system"]["thought_process"][4].get<std::string>()) != std::string::npos);
  std::string user = body["messages"][1]["content"];
  CHECK(user.find("- Pick(?object: ingredient or container or tool, ?hand: hand") != std::string::npos);
  CHECK(user.find("- onion (ingredient): place Left storage, status whole") != std::string::npos);
  CHECK(user.find("Scene 4") != std::string::npos);
  CHECK(user.find("onion: place frying pan, status cut") != std::string::npos);
  REQUIRE(prompt_file["few_shot"].size() >= 2);
  for (const json& example : prompt_file["few_shot"]) CHECK(user.find(example["reply"].dump()) != std::string::npos);
  // The examples are other kitchens: no example names a thing only the recipe's kitchen has.
  for (const json& example : prompt_file["few_shot"]) CHECK(example["kitchen"].get<std::string>().find("beef") == std::string::npos);
  json schema = llm::response_format_schema(llm::schemas::llm_plan_reply);
  CHECK(user.find(schema.dump(2)) != std::string::npos);  // the schema pasted into the prompt
  CHECK(body["response_format"]["type"] == "json_schema");
  CHECK(body["response_format"]["json_schema"]["name"] == "plan_reply");
  CHECK(body["response_format"]["json_schema"]["strict"] == true);
  CHECK(body["response_format"]["json_schema"]["schema"] == schema);
}

TEST_CASE("a wrong hand is fed back, naming the hand, and the LLM re-plans from that step") {
  const auto& correct = kitchen().correct.steps;
  auto [bad_step, with_wrong_hand] = wrong_hand(kitchen().correct);
  std::string wrong = *with_wrong_hand[bad_step].argument("hand");
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(reply_with(with_wrong_hand)));
  server.enqueue(OpenAiTestServer::assistant(reply_with(correct, bad_step)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.rounds == 2);
  REQUIRE(result.report.per_round.size() == 2);
  CHECK(result.report.per_round[0].verdict == llm::RoundVerdict::StepFailed);
  CHECK(result.report.per_round[0].steps_accepted == bad_step);
  CHECK(result.report.per_round[1].verdict == llm::RoundVerdict::Accepted);
  CHECK(result.plan.steps.size() == correct.size());
  check_valid(result.plan);

  auto requests = server.requests();
  REQUIRE(requests.size() == 2);
  json second = requests[1].json();
  REQUIRE(second["messages"].size() == 4);
  CHECK(second["messages"][2]["role"] == "assistant");
  std::string feedback = last_user_message(second);
  INFO(feedback);
  CHECK(feedback.find("Step " + std::to_string(bad_step + 1) + " (") == 0);
  // The fixture's first step is the right hand's pick from the Right storage.
  CHECK(bad_step == 0);
  CHECK(feedback.find(wrong + " cannot reach Right storage; it reaches Left storage, Workspace") != std::string::npos);
  CHECK(feedback.find("from step " + std::to_string(bad_step + 1)) != std::string::npos);
  CHECK(feedback.find("The kitchen after the steps that hold") != std::string::npos);
  // The transcript keeps the verdict and the feedback of the failed round.
  CHECK(result.transcript["rounds"][0]["verdict"] == "step failed");
  CHECK(result.transcript["rounds"][0]["feedback"] == feedback);
}

TEST_CASE("a reply that is not JSON, or not in the schema, is a failed round with its own feedback") {
  const auto& correct = kitchen().correct.steps;
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant("Sure! First pick up the knife with the right hand."));
  server.enqueue(OpenAiTestServer::assistant(R"({"thoughts": "", "steps": "Pick | knife"})"));
  server.enqueue(OpenAiTestServer::assistant(reply_with(correct)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.rounds == 3);
  CHECK(result.report.per_round[0].verdict == llm::RoundVerdict::MalformedReply);
  CHECK(result.report.per_round[1].verdict == llm::RoundVerdict::MalformedReply);
  auto requests = server.requests();
  REQUIRE(requests.size() == 3);
  std::string not_json = last_user_message(requests[1].json());
  CHECK(not_json.find("the reply is not JSON") != std::string::npos);
  CHECK(not_json.find("Give the plan from step 1.") != std::string::npos);
  std::string off_schema = last_user_message(requests[2].json());
  CHECK(off_schema.find("does not follow the reply schema: /steps: expected array, got string") != std::string::npos);
}

TEST_CASE("a plan that stops short gets the unmet targets back and is continued") {
  const auto& correct = kitchen().correct.steps;
  const size_t half = correct.size() / 2;
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(reply_with(correct, 0, half)));
  server.enqueue(OpenAiTestServer::assistant(reply_with(correct, half)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.per_round.at(0).verdict == llm::RoundVerdict::TargetsUnmet);
  CHECK_FALSE(result.report.per_round.at(0).failures.empty());
  std::string feedback = last_user_message(server.requests().at(1).json());
  CHECK(feedback.find("All " + std::to_string(half) + " steps so far hold, but scene") == 0);
  CHECK(feedback.find("from step " + std::to_string(half + 1) + " on") != std::string::npos);
  check_valid(result.plan);
}

TEST_CASE("a reply that never recovers ends at the round limit, then the offline planner repairs") {
  // Three good steps, then a motion the library does not have, every round.
  std::vector<task::PlanStep> steps =
      plan_from_text(stir_fry(),
                     "Pick | frying pan | Right hand | Right storage\n"
                     "Place | frying pan | Right hand | stove\n"
                     "Pick | meat tray | Left hand | Left storage\n",
                     "three_steps.txt")
          .steps;
  steps.push_back(task::PlanStep{"Teleport", {{"", "beef"}, {"", "frying pan"}}, 2, 0});
  SECTION("with repair") {
    OpenAiTestServer server;
    server.enqueue(OpenAiTestServer::assistant(reply_with(steps)));
    for (int i = 0; i < 3; ++i) server.enqueue(OpenAiTestServer::assistant(reply_with({steps.back()})));
    llm::LlmPlannerSettings settings;
    settings.max_rounds = 4;
    llm::LlmPlanResult result = run(server, settings, {}, stir_fry());
    CHECK(server.requests().size() == 4);
    CHECK(result.report.rounds == 4);
    REQUIRE(result.report.per_round.size() == 4);
    for (const auto& round : result.report.per_round) CHECK(round.verdict == llm::RoundVerdict::StepFailed);
    CHECK(result.report.per_round[0].failures.at(0).find("unknown motion 'Teleport'") != std::string::npos);
    CHECK(result.report.llm_steps == 3);
    CHECK(result.report.repaired);
    CHECK(result.report.solved);
    CHECK(result.report.repaired_steps == result.plan.steps.size() - 3);
    CHECK(result.report.repaired_steps > 0);
    REQUIRE(result.plan.steps.size() > 3);
    for (size_t i = 0; i < 3; ++i) CHECK(result.plan.steps[i].arguments == steps[i].arguments);
    CHECK(result.transcript["repair"]["from_step"] == 4);
    CHECK(result.transcript["repair"]["solved"] == true);
    check_valid(result.plan, stir_fry());
  }
  SECTION("without repair the failure is reported") {
    OpenAiTestServer server;
    for (int i = 0; i < 5; ++i) server.enqueue(OpenAiTestServer::assistant(reply_with(steps, 3)));
    llm::LlmPlannerSettings settings;
    settings.repair = false;
    llm::LlmPlanResult result = run(server, settings);
    CHECK(server.requests().size() == 5);  // the default round limit
    CHECK(result.report.rounds == 5);
    CHECK_FALSE(result.report.solved);
    CHECK_FALSE(result.report.repaired);
    CHECK(result.plan.steps.empty());
    CHECK(result.report.failure.find("no valid plan after 5 rounds (repair off)") == 0);
    CHECK(result.report.failure.find("Teleport") != std::string::npos);
    CHECK(result.transcript["repair"].is_null());
    CHECK(result.transcript["result"]["solved"] == false);
  }
}

TEST_CASE("steps after the last scene is reached are dropped, so they cannot undo a target") {
  std::vector<task::PlanStep> steps = kitchen().correct.steps;
  // Pouring the rice bowl back into the pan would undo the last scene.
  const task::Plan extra = plan_from_text(kitchen(),
                                          "Place | frying pan | Left hand | stove\n"
                                          "Pick | rice bowl | Left hand | Left storage\n"
                                          "Pour | rice bowl | Left hand | frying pan\n",
                                          "extra.txt");
  steps.insert(steps.end(), extra.steps.begin(), extra.steps.end());
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(reply_with(steps)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.rounds == 1);
  REQUIRE(result.report.per_round.size() == 1);
  CHECK(result.report.per_round[0].steps_proposed == steps.size());
  CHECK(result.report.per_round[0].steps_accepted == kitchen().correct.steps.size());
  CHECK(result.report.per_round[0].steps_ignored == 3);
  CHECK(result.transcript["rounds"][0]["steps_ignored"] == 3);
  CHECK(result.plan.steps.size() == kitchen().correct.steps.size());
  check_valid(result.plan);
}

TEST_CASE("a 429 is retried after the server's Retry-After, inside the round") {
  OpenAiTestServer server;
  OpenAiTestServer::Reply busy = OpenAiTestServer::error(429, "rate limit reached");
  busy.headers.emplace_back("Retry-After", "0");
  server.enqueue(busy);
  server.enqueue(busy);
  server.enqueue(OpenAiTestServer::assistant(reply_with(kitchen().correct.steps)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.rounds == 1);
  CHECK(server.requests().size() == 3);
  CHECK(result.transcript["rounds"][0]["http_attempts"] == 3);

  // With the retries spent, the 429 is an error that names the status, not a failed round.
  server.enqueue(busy);
  server.enqueue(busy);
  llm::ChatSettings settings = server.client_settings();
  settings.max_retries = 1;
  try {
    run(server, {}, settings);
    FAIL("a rate-limited server did not fail the run");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::Failed);
    CHECK(std::string(error.what()).find("429") != std::string::npos);
  }
  CHECK(server.pending() == 0);
}

TEST_CASE("an HTTP 500 is retried inside the round, and a stalled server is a clear error") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::error(500, "overloaded"));
  server.enqueue(OpenAiTestServer::assistant(reply_with(kitchen().correct.steps)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  CHECK(result.report.rounds == 1);
  CHECK(result.transcript["rounds"][0]["http_attempts"] == 2);

  // A stall in the second round: the error names the timeout, and the transcript keeps round 1
  // and the request that got no answer.
  auto [bad_step, with_wrong_hand] = wrong_hand(kitchen().correct);
  server.enqueue(OpenAiTestServer::assistant(reply_with(with_wrong_hand)));
  auto stalled = OpenAiTestServer::assistant(reply_with(kitchen().correct.steps, bad_step));
  stalled.delay = std::chrono::milliseconds(10'000);
  server.enqueue(stalled);
  llm::ChatSettings settings = server.client_settings();
  settings.total_timeout = std::chrono::milliseconds(300);
  llm::ChatClient client(settings);
  llm::LlmPlanner planner(client, kitchen().world, kitchen().targets);
  try {
    planner.plan();
    FAIL("a stalled server did not fail the run");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::Failed);
    CHECK(std::string(error.what()).find("no answer within the timeout") != std::string::npos);
  }
  const json& transcript = planner.transcript();
  REQUIRE(transcript["rounds"].size() == 2);
  CHECK(transcript["rounds"][0]["verdict"] == "step failed");
  CHECK(transcript["rounds"][1]["messages"][0]["content"][0]["text"] == transcript["rounds"][0]["feedback"]);
  CHECK(transcript["rounds"][1]["error"].get<std::string>().find("no answer within the timeout") != std::string::npos);
  CHECK(transcript["result"]["solved"] == false);
  CHECK(transcript["result"]["rounds"] == 1);
  CHECK(transcript["result"]["llm_steps"] == bad_step);
}

TEST_CASE("the transcript has prompts, replies and verdicts, and never the API key") {
  auto [bad_step, with_wrong_hand] = wrong_hand(kitchen().correct);
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(reply_with(with_wrong_hand)));
  server.enqueue(OpenAiTestServer::assistant(reply_with(kitchen().correct.steps, bad_step)));
  llm::ChatSettings settings = server.client_settings();
  settings.api_key = "sk-transcript-secret-42";
  llm::LlmPlanResult result = run(server, {}, settings);
  CHECK(server.requests().at(0).headers.at("authorization") == "Bearer sk-transcript-secret-42");
  const json& transcript = result.transcript;
  CHECK(transcript.dump().find("sk-transcript-secret-42") == std::string::npos);
  CHECK(transcript["format"] == "foonkb-llm-transcript/1");
  CHECK(transcript["client"]["model"] == "test-model");
  REQUIRE(transcript["rounds"].size() == 2);
  CHECK(transcript["rounds"][0]["messages"].size() == 2);  // system and user prompt
  CHECK(transcript["rounds"][0]["messages"][0]["role"] == "system");
  CHECK(transcript["rounds"][1]["messages"].size() == 1);  // the feedback only
  CHECK(transcript["rounds"][1]["messages"][0]["content"][0]["text"] == transcript["rounds"][0]["feedback"]);
  CHECK(transcript["rounds"][0]["reply"] == reply_with(with_wrong_hand));
  CHECK(transcript["rounds"][1]["verdict"] == "accepted");
  CHECK(transcript["result"]["solved"] == true);
  CHECK(transcript["response_format"]["json_schema"]["name"] == "plan_reply");
}

TEST_CASE("a server that echoes the key in a reply: the transcript and the next round hold '[api key]'") {
  OpenAiTestServer server;
  const std::string key = "sk-echoed-secret-7";
  server.enqueue(OpenAiTestServer::assistant("I saw your key " + key + ", here is no plan"));
  server.enqueue(OpenAiTestServer::assistant(reply_with(kitchen().correct.steps)));
  llm::ChatSettings settings = server.client_settings();
  settings.api_key = key;
  llm::LlmPlanResult result = run(server, {}, settings);
  CHECK(result.report.solved);
  CHECK(result.transcript.dump().find(key) == std::string::npos);
  CHECK(result.transcript["rounds"][0]["reply"] == "I saw your key [api key], here is no plan");
  const auto requests = server.requests();
  REQUIRE(requests.size() == 2);
  CHECK(requests[1].body.find(key) == std::string::npos);
}

TEST_CASE("a huge malformed reply goes back to the model cut to max_echo_bytes, so requests do not grow") {
  OpenAiTestServer server;
  const std::string garbage(3'000'000, 'x');  // under the reply cap, far over the echo cap
  server.enqueue(OpenAiTestServer::assistant(garbage));
  server.enqueue(OpenAiTestServer::assistant(reply_with(kitchen().correct.steps)));
  llm::LlmPlanResult result = run(server);
  CHECK(result.report.solved);
  const auto requests = server.requests();
  REQUIRE(requests.size() == 2);
  CHECK(requests[1].body.size() < requests[0].body.size() + 2 * llm::ChatSettings{}.max_echo_bytes);
  const json second = requests[1].json();
  const std::string echoed = second["messages"][2]["content"].is_string()
                                 ? second["messages"][2]["content"].get<std::string>()
                                 : second["messages"][2]["content"][0]["text"].get<std::string>();
  CHECK(echoed.size() < llm::ChatSettings{}.max_echo_bytes + 100);
  CHECK(echoed.find("more bytes of the reply cut]") != std::string::npos);
}

TEST_CASE("per-scene mode: one conversation per scene from where the scenes before left the kitchen") {
  const std::vector<task::PlanStep>& steps = kitchen().correct.steps;
  // Each conversation gets the rest of the correct plan; only its own scene's steps count.
  std::vector<size_t> conversation_starts;
  for (size_t i = 0; i < steps.size(); ++i)
    if (i == 0 || steps[i].scene != steps[i - 1].scene) conversation_starts.push_back(i);
  REQUIRE(conversation_starts.size() > 2);
  OpenAiTestServer server;
  for (size_t start : conversation_starts) server.enqueue(OpenAiTestServer::assistant(reply_with(steps, start)));
  llm::LlmPlannerSettings settings;
  settings.per_scene = true;
  settings.max_rounds = 1;
  llm::LlmPlanResult result = run(server, settings);
  CHECK(result.report.solved);
  CHECK_FALSE(result.report.repaired);
  CHECK(server.pending() == 0);
  REQUIRE(result.report.rounds == static_cast<int>(conversation_starts.size()));
  const auto requests = server.requests();
  REQUIRE(requests.size() == conversation_starts.size());
  for (size_t c = 0; c < conversation_starts.size(); ++c) {
    INFO("conversation " << c + 1);
    const json body = requests[c].json();
    // A new conversation each time: the system message and one user message about that scene.
    REQUIRE(body["messages"].size() == 2);
    CHECK(body["messages"][0]["role"] == "system");
    const int scene = steps[conversation_starts[c]].scene;
    CHECK_THAT(last_user_message(body), Catch::Contains("Now give the actions for scene " + std::to_string(scene) + " above only"));
    CHECK(result.transcript["rounds"][c]["scene"] == scene);
    CHECK(result.transcript["rounds"][c]["verdict"] == "accepted");
    const size_t end = c + 1 < conversation_starts.size() ? conversation_starts[c + 1] : steps.size();
    CHECK(result.report.per_round[c].steps_accepted == end - conversation_starts[c]);
    CHECK(result.report.per_round[c].steps_ignored == steps.size() - end);
  }
  // The second conversation's kitchen is where the first left it: the pan is on the stove.
  CHECK_THAT(last_user_message(requests[1].json()), Catch::Contains("frying pan (container): place stove"));
  CHECK_THAT(last_user_message(requests[0].json()), !Catch::Contains("frying pan (container): place stove"));
  CHECK(result.transcript["planner"]["mode"] == "scene");
  CHECK(result.plan.steps.size() == steps.size());
  check_valid(result.plan);
}

TEST_CASE("per-scene mode: a scene's rounds are its own, and its failure ends the plan at that scene") {
  OpenAiTestServer server;
  const std::vector<task::PlanStep>& steps = kitchen().correct.steps;
  size_t second = 1;
  while (steps[second].scene == steps[0].scene) ++second;
  // Scene one right at once; the next scene's conversation gets two replies that are not JSON.
  server.enqueue(OpenAiTestServer::assistant(reply_with(steps, 0, second)));
  for (int round = 0; round < 2; ++round) server.enqueue(OpenAiTestServer::assistant("Let me think about the beef."));
  llm::LlmPlannerSettings settings;
  settings.per_scene = true;
  settings.max_rounds = 2;
  settings.repair = false;
  llm::LlmPlanResult result = run(server, settings);
  CHECK_FALSE(result.report.solved);
  CHECK(result.report.rounds == 3);
  CHECK(server.pending() == 0);
  CHECK(result.plan.steps.size() == second);
  const auto requests = server.requests();
  REQUIRE(requests.size() == 3);
  CHECK(requests[1].json()["messages"].size() == 2);  // a new conversation
  CHECK(requests[2].json()["messages"].size() == 4);  // its reply and the feedback added
  CHECK(result.transcript["rounds"][2]["scene"] == steps[second].scene);
  CHECK(result.report.per_round[2].cause == "malformed reply");
}
