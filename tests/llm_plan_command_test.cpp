// `foonkb plan --planner llm` end to end: the binary talks real HTTP to the loopback server, writes
// the plan, its text form and the transcript, and merges the plan once. Beef stir-fry keeps the
// kitchen's offline repair cheap.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/scripted_plans.h"

using foonkb::test::OpenAiTestServer;
using foonkb::test::contains;
using foonkb::test::read_file;
namespace test = foonkb::test;
using nlohmann::json;

namespace {

const std::string kKitchen = test::environment_file().string();
const std::string kTargets = test::targets_file("beef_stir_fry").string();
const std::string kApiKey = "sk-end-to-end-secret-7";

// The correct plan in the reply format, from step `from` (0-based) on, the pan placed by `second_hand`.
std::string stir_fry_reply(size_t from = 0, const std::string& second_hand = "Right hand") {
  test::ScriptedPlan plan = test::beef_stir_fry_plan();
  plan[1].arguments[1] = second_hand;
  return test::plan_reply(plan, from);
}

// The key is only ever taken from the environment; the URL and model are given as flags.
test::CommandResult plan_llm(const std::filesystem::path& folder, const OpenAiTestServer& server,
                                const std::string& extra = "", const std::string& timeout_seconds = "10") {
  setenv("FOONKB_LLM_API_KEY", kApiKey.c_str(), 1);
  unsetenv("FOONKB_LLM_URL");
  unsetenv("FOONKB_LLM_MODEL");
  auto result = test::run_foonkb(folder, "plan --planner llm --llm-url " + server.base_url() +
                                                " --model test-model --timeout " + timeout_seconds + " --env '" + kKitchen + "' --targets '" + kTargets +
                                                "' --out plan.json " + extra);
  unsetenv("FOONKB_LLM_API_KEY");
  return result;
}

}  // namespace

TEST_CASE("plan --planner llm writes plan, text and transcript, merges once, never shows the key") {
  const auto folder = test::scratch_folder("llm_plan_command");
  OpenAiTestServer server;
  // Step 2 with the wrong hand, then the rest from step 2 after the feedback.
  server.enqueue(OpenAiTestServer::assistant(stir_fry_reply(0, "Left hand")));
  server.enqueue(OpenAiTestServer::assistant(stir_fry_reply(1)));
  auto first = plan_llm(folder, server);
  INFO(first.output);
  REQUIRE(first.exit_code == 0);
  CHECK(contains(first.output, "plan: 10 steps for beef_stir_fry (llm, test-model)\n"));
  CHECK(contains(first.output, "re-planning rounds: 1\n"));
  CHECK(contains(first.output, "failed checks repaired: 1\n"));
  CHECK(contains(first.output, "note: round 1: step failed (1 of 10 steps held): Left hand must hold frying pan"));
  CHECK(contains(first.output, "note: round 2: accepted (9 of 9 steps held)"));
  CHECK(contains(first.output, "merged: 10 new units"));
  CHECK_FALSE(contains(first.output, kApiKey));

  const auto requests = server.requests();
  REQUIRE(requests.size() == 2);
  CHECK(requests[0].path == "/v1/chat/completions");
  CHECK(requests[0].headers.at("authorization") == "Bearer " + kApiKey);
  CHECK_FALSE(contains(requests[0].body, kApiKey));

  const json plan = json::parse(read_file(folder / "plan.json"));
  REQUIRE(plan["steps"].size() == 10);
  CHECK(plan["recipe"] == "beef_stir_fry");
  CHECK(plan["steps"][1] ==
        json({{"motion", "Place"}, {"object", "frying pan"}, {"hand", "Right hand"}, {"location", "stove"}, {"scene", 1}}));
  CHECK(contains(read_file(folder / "plan.txt"), "Cook | frying pan | Right hand | spatula | stove\n"));
  const std::string transcript_text = read_file(folder / "plan.transcript.json");
  CHECK_FALSE(contains(transcript_text, kApiKey));
  const json transcript = json::parse(transcript_text);
  CHECK(transcript["format"] == "foonkb-llm-transcript/1");
  CHECK(transcript["client"]["api_key"] == "set (not recorded)");
  REQUIRE(transcript["rounds"].size() == 2);
  CHECK(transcript["rounds"][0]["verdict"] == "step failed");
  CHECK(contains(transcript["rounds"][0]["feedback"].get<std::string>(), "Left hand must hold frying pan"));
  CHECK(transcript["rounds"][1]["verdict"] == "accepted");
  CHECK(transcript["result"]["solved"] == true);

  // The same plan again: nothing new in the knowledge base.
  const std::string before = test::database_dump(folder / "foonkb.db");
  server.enqueue(OpenAiTestServer::assistant(stir_fry_reply()));
  auto second = plan_llm(folder, server);
  INFO(second.output);
  CHECK(second.exit_code == 0);
  CHECK(contains(second.output, "merged: already known, nothing added"));
  CHECK(test::database_dump(folder / "foonkb.db") == before);
}

TEST_CASE("plan --planner llm --no-repair fails with exit 4 after the round limit, keeps only the transcript") {
  const auto folder = test::scratch_folder("llm_plan_command_no_repair");
  OpenAiTestServer server;
  for (int i = 0; i < 2; ++i) server.enqueue(OpenAiTestServer::assistant("I would start with the pan."));
  auto result = plan_llm(folder, server, "--max-rounds 2 --no-repair");
  INFO(result.output);
  CHECK(result.exit_code == 4);
  CHECK(server.requests().size() == 2);
  CHECK(server.pending() == 0);
  CHECK(contains(result.output, "round 2: malformed reply: the reply is not JSON"));
  CHECK(contains(result.output, "foonkb: " + kTargets + ": no plan: no valid plan after 2 rounds (repair off)"));
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "plan.txt"));
  CHECK_FALSE(std::filesystem::exists(folder / "foonkb.db"));
  const json transcript = json::parse(read_file(folder / "plan.transcript.json"));
  CHECK(transcript["rounds"].size() == 2);
  CHECK(transcript["result"]["solved"] == false);

  SECTION("with repair the offline planner finishes the plan") {
    for (int i = 0; i < 2; ++i) server.enqueue(OpenAiTestServer::assistant("I would start with the pan."));
    auto repaired = plan_llm(folder, server, "--max-rounds 2");
    INFO(repaired.output);
    CHECK(repaired.exit_code == 0);
    CHECK(contains(repaired.output, "note: repair: the offline planner added "));
    CHECK(contains(repaired.output, "failed checks repaired: 2\n"));
    CHECK(std::filesystem::exists(folder / "plan.json"));
  }
}

TEST_CASE("plan --planner llm against a stalled endpoint fails with exit 4 and keeps the transcript") {
  const auto folder = test::scratch_folder("llm_plan_command_stalled");
  OpenAiTestServer server;
  auto stalled = OpenAiTestServer::assistant(stir_fry_reply());
  stalled.delay = std::chrono::milliseconds(10'000);
  server.enqueue(stalled);
  auto result = plan_llm(folder, server, "", "0.3");
  INFO(result.output);
  CHECK(result.exit_code == 4);
  CHECK(contains(result.output, "no answer within the timeout"));
  CHECK_FALSE(contains(result.output, kApiKey));
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "foonkb.db"));
  const std::string transcript_text = read_file(folder / "plan.transcript.json");
  CHECK_FALSE(contains(transcript_text, kApiKey));
  const json transcript = json::parse(transcript_text);
  REQUIRE(transcript["rounds"].size() == 1);
  CHECK(contains(transcript["rounds"][0]["error"].get<std::string>(), "no answer within the timeout"));
  CHECK(transcript["rounds"][0]["messages"].size() == 2);
}

TEST_CASE("plan --planner llm without an endpoint is a usage error naming what is missing") {
  const auto folder = test::scratch_folder("llm_plan_command_usage");
  unsetenv("FOONKB_LLM_URL");
  unsetenv("FOONKB_LLM_MODEL");
  auto result = test::run_foonkb(folder, "plan --planner llm --env '" + kKitchen + "' --targets '" + kTargets +
                                             "' --out plan.json");
  INFO(result.output);
  CHECK(result.exit_code == 1);
  CHECK(contains(result.output, "FOONKB_LLM_URL"));
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "foonkb.db"));
}
