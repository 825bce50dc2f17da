// `foonkb experiment` end to end: the binary plans each recipe of a folder with the few-shot LLM
// alone, the LLM with FOON feedback and the offline planner, against a loopback server that
// replays the errors real models make, and the table is checked row by row. Also `foonkb plan`
// with a model that never gets it right: the round limit, exit 4, the transcript and nothing else.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/scripted_plans.h"

using foonkb::test::OpenAiTestServer;
using foonkb::test::contains;
using foonkb::test::read_file;
namespace test = foonkb::test;
using nlohmann::json;

namespace {

const std::string kKitchen = test::environment_file().string();

// data/recipes/tomato_salad in the dual UR3e kitchen: the sauce goes onto the board while the
// tomato is there, because the Left hand that holds the sauce cup cannot reach the plate.
test::ScriptedPlan tomato_salad_plan() {
  return {
      {"Pick", {"tomato", "Left hand", "Left storage"}},
      {"Place", {"tomato", "Left hand", "cutting board"}},
      {"Pick", {"sauce cup", "Left hand", "Left storage"}},
      {"Pick", {"knife", "Right hand", "Right storage"}},
      {"Cut", {"tomato", "Right hand", "knife", "cutting board"}},
      {"Place", {"knife", "Right hand", "Right storage"}},
      {"Pour", {"sauce cup", "Left hand", "cutting board"}},
      {"Pick", {"cutting board", "Right hand", "Workspace"}},
      {"Pour", {"cutting board", "Right hand", "plate"}},
  };
}

// A recipe folder of project recipes, copied.
std::filesystem::path recipe_folder(const std::filesystem::path& folder, const std::vector<std::string>& recipes) {
  const std::filesystem::path recipes_folder = folder / "recipes";
  for (const std::string& recipe : recipes) {
    std::filesystem::create_directories(recipes_folder / recipe);
    std::filesystem::copy_file(test::targets_file(recipe), recipes_folder / recipe / "targets.json");
  }
  return recipes_folder;
}

test::CommandResult experiment(const std::filesystem::path& folder, const OpenAiTestServer& server,
                               const std::filesystem::path& recipes, const std::string& extra = "") {
  unsetenv("FOONKB_LLM_URL");
  unsetenv("FOONKB_LLM_MODEL");
  unsetenv("FOONKB_LLM_API_KEY");
  return test::run_foonkb(folder, "experiment --llm-url " + server.base_url() + " --model test-model --timeout 10 --env " +
                                      test::quoted(kKitchen) + " --recipes " + test::quoted(recipes.string()) +
                                      " --out results " + extra,
                          (folder / "foonkb.db").string());
}

const json& run_of(const json& results, const std::string& recipe, const std::string& planner, size_t run = 1) {
  for (const json& row : results["recipes"])
    if (row["recipe"] == recipe) return row["planners"][planner]["runs"].at(run - 1);
  FAIL("no row for " + recipe);
  throw;
}

}  // namespace

TEST_CASE("experiment: the table row by row against a server replaying the errors real models make") {
  const auto folder = test::scratch_folder("llm_experiment");
  const auto recipes = recipe_folder(folder, {"tomato_salad", "beef_stir_fry"});
  const test::ScriptedPlan beef = test::beef_stir_fry_plan();
  const test::ScriptedPlan tomato = tomato_salad_plan();
  OpenAiTestServer server;
  // Recipes by name, then the planners, then the runs. beef_stir_fry, llm-only: the pan placed by the
  // hand that does not hold it.
  test::ScriptedPlan wrong_hand = beef;
  wrong_hand[1].arguments[1] = "Left hand";
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(wrong_hand)));
  // llm-foon: cut-off JSON, then a wok the kitchen lacks, then the plan.
  server.enqueue(OpenAiTestServer::assistant(R"({"thoughts": "Pan first.", "steps": [{"scene": 1, "motion": "Pick")"));
  test::ScriptedPlan wok = beef;
  wok[0].arguments[0] = "wok";
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(wok)));
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(beef)));
  // tomato_salad, llm-only: right at once.
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(tomato)));
  // llm-foon: the tomato onto the plate first (scenes 1 and 2 hold), which leaves the sauce out of
  // the Left hand's reach in scene 3; then the rest from the failed step, the last step missing;
  // then the last step.
  test::ScriptedPlan plate_first = {tomato[0], tomato[1], tomato[3], tomato[4], tomato[5], tomato[7], tomato[8],
                                    tomato[2], {"Pour", {"sauce cup", "Left hand", "plate"}}};
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(plate_first)));
  // From the failed step 9 on: both things put down, the sauce cup passed to the Right hand.
  const test::ScriptedPlan pass_the_cup = {{"Place", {"cutting board", "Right hand", "Workspace"}},
                                           {"Place", {"sauce cup", "Left hand", "Workspace"}},
                                           {"Pick", {"sauce cup", "Right hand", "Workspace"}},
                                           {"Pour", {"sauce cup", "Right hand", "plate"}}};
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(pass_the_cup)));

  auto result = experiment(folder, server, recipes, "--max-rounds 3");
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  CHECK(server.pending() == 0);
  CHECK(server.requests().size() == 7);
  CHECK_FALSE(std::filesystem::exists(folder / "foonkb.db"));  // nothing merged
  const json results = json::parse(read_file(folder / "results" / "results.json"));
  INFO(results.dump(2));
  CHECK(results["format"] == "foonkb-experiment/1");
  CHECK(results["planners"] == json({"llm-only", "llm-foon", "offline"}));
  REQUIRE(results["recipes"].size() == 2);
  CHECK(results["recipes"][0]["recipe"] == "beef_stir_fry");

  const json& beef_only = run_of(results, "beef_stir_fry", "llm-only");
  CHECK(beef_only["complete"] == false);
  CHECK(beef_only["rounds"] == 1);
  CHECK(beef_only["causes"] == json::parse(R"([{"round": 1, "kind": "precondition", "detail": "Left hand must hold frying pan; it is empty"}])"));
  const json& beef_foon = run_of(results, "beef_stir_fry", "llm-foon");
  CHECK(beef_foon["complete"] == true);
  CHECK(beef_foon["rounds"] == 3);
  CHECK(beef_foon["steps"] == 10);
  REQUIRE(beef_foon["causes"].size() == 2);
  CHECK(beef_foon["causes"][0]["kind"] == "malformed reply");
  CHECK(contains(beef_foon["causes"][0]["detail"].get<std::string>(), "the reply is not JSON"));
  CHECK(beef_foon["causes"][1]["kind"] == "unknown name");
  CHECK(beef_foon["causes"][1]["detail"] == "nothing in the kitchen is named 'wok' (?object)");
  const json& beef_offline = run_of(results, "beef_stir_fry", "offline");
  CHECK(beef_offline["complete"] == true);
  CHECK(beef_offline["rounds"] == 0);
  CHECK(beef_offline["causes"].empty());
  CHECK(beef_offline["transcript"].is_null());

  const json& tomato_only = run_of(results, "tomato_salad", "llm-only");
  CHECK(tomato_only["complete"] == true);
  CHECK(tomato_only["rounds"] == 1);
  CHECK(tomato_only["steps"] == 9);
  CHECK(tomato_only["causes"].empty());
  const json& tomato_foon = run_of(results, "tomato_salad", "llm-foon");
  CHECK(tomato_foon["complete"] == true);
  CHECK(tomato_foon["rounds"] == 2);
  CHECK(tomato_foon["steps"] == 12);
  CHECK(tomato_foon["causes"] == json::parse(R"([{"round": 1, "kind": "precondition",
      "detail": "Left hand cannot reach Right storage (where plate is); it reaches Left storage, Workspace"}])"));
  CHECK(run_of(results, "tomato_salad", "offline")["complete"] == true);

  const json& totals = results["totals"];
  CHECK(totals["llm-only"] == json::parse(R"({"runs": 2, "complete": 1, "success_rate": 0.5, "mean_rounds_complete": 1.0,
                                              "causes": {"precondition": 1}})"));
  CHECK(totals["llm-foon"] == json::parse(R"({"runs": 2, "complete": 2, "success_rate": 1.0, "mean_rounds_complete": 2.5,
                                              "causes": {"malformed reply": 1, "precondition": 1, "unknown name": 1}})"));
  CHECK(totals["offline"]["complete"] == 2);

  // The Markdown table says the same, one row per recipe, planner and run.
  const std::string markdown = read_file(folder / "results" / "results.md");
  CHECK(contains(markdown, "| beef_stir_fry | llm-only | 1 | no | 1 | 1 | round 1 precondition: Left hand must hold frying pan; it is empty |\n"));
  CHECK(contains(markdown, "| beef_stir_fry | llm-foon | 1 | yes | 3 | 10 | round 1 malformed reply: the reply is not JSON"));
  CHECK(contains(markdown, "| beef_stir_fry | offline | 1 | yes | - | 9 |  |\n"));
  CHECK(contains(markdown, "| tomato_salad | llm-only | 1 | yes | 1 | 9 |  |\n"));
  CHECK(contains(markdown, "| tomato_salad | llm-foon | 1 | yes | 2 | 12 | round 1 precondition: "));
  CHECK(contains(markdown, "| llm-only | 1/2 | 50% | 1.00 | precondition 1 |\n"));
  CHECK(contains(markdown, "| llm-foon | 2/2 | 100% | 2.50 | malformed reply 1, precondition 1, unknown name 1 |\n"));
  CHECK(contains(markdown, "| offline | 2/2 | 100% | - |  |\n"));
  CHECK(contains(result.output, "llm-foon: 2 of 2 complete valid plans, 2.50 rounds on average"));

  // Every LLM run's transcript, its rounds as the table counts them.
  const json transcript = json::parse(read_file(folder / "results" / beef_foon["transcript"].get<std::string>()));
  CHECK(beef_foon["transcript"] == "transcripts/beef_stir_fry-llm-foon-1.json");
  REQUIRE(transcript["rounds"].size() == 3);
  CHECK(transcript["rounds"][1]["cause"] == "unknown name");
  CHECK(transcript["planner"] == json({{"max_rounds", 3}, {"repair", false}, {"mode", "recipe"}}));
  CHECK(results["llm_mode"] == "recipe");
  CHECK(json::parse(read_file(folder / "results/transcripts/beef_stir_fry-llm-only-1.json"))["planner"]["max_rounds"] == 1);
  CHECK(std::filesystem::exists(folder / "results/transcripts/tomato_salad-llm-only-1.json"));
  CHECK(std::filesystem::exists(folder / "results/transcripts/tomato_salad-llm-foon-1.json"));
}

TEST_CASE("experiment: endless wrong plans end at the round limit and every run counts") {
  const auto folder = test::scratch_folder("llm_experiment_round_limit");
  const auto recipes = recipe_folder(folder, {"beef_stir_fry"});
  const test::ScriptedPlan beef = test::beef_stir_fry_plan();
  test::ScriptedPlan wrong_hand = beef;
  wrong_hand[1].arguments[1] = "Left hand";
  OpenAiTestServer server;
  // llm-only, both runs: the last step missing, so the beef never reaches the plate.
  for (int run = 1; run <= 2; ++run)
    server.enqueue(OpenAiTestServer::assistant(test::plan_reply(beef, 0, beef.size() - 1)));
  // llm-foon, both runs: the wrong hand, and again from the step that failed.
  for (int run = 1; run <= 2; ++run) {
    server.enqueue(OpenAiTestServer::assistant(test::plan_reply(wrong_hand)));
    server.enqueue(OpenAiTestServer::assistant(test::plan_reply(wrong_hand, 1)));
  }
  auto result = experiment(folder, server, recipes, "--max-rounds 2 --runs 2");
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  CHECK(server.pending() == 0);
  const json results = json::parse(read_file(folder / "results" / "results.json"));
  INFO(results.dump(2));
  for (size_t run = 1; run <= 2; ++run) {
    const json& only = run_of(results, "beef_stir_fry", "llm-only", run);
    CHECK(only["complete"] == false);
    CHECK(only["steps"] == 9);
    REQUIRE(only["causes"].size() == 1);
    CHECK(only["causes"][0]["kind"] == "targets unmet");
    const json& foon = run_of(results, "beef_stir_fry", "llm-foon", run);
    CHECK(foon["complete"] == false);
    CHECK(foon["rounds"] == 2);
    CHECK(foon["steps"] == 1);
    CHECK(foon["causes"] == json::parse(R"([{"round": 1, "kind": "precondition", "detail": "Left hand must hold frying pan; it is empty"},
                                           {"round": 2, "kind": "precondition", "detail": "Left hand must hold frying pan; it is empty"}])"));
    CHECK(contains(foon["failure"].get<std::string>(), "no valid plan after 2 rounds"));
  }
  const json& totals = results["totals"];
  CHECK(totals["llm-only"] == json::parse(R"({"runs": 2, "complete": 0, "success_rate": 0.0, "mean_rounds_complete": 0.0,
                                              "causes": {"targets unmet": 2}})"));
  CHECK(totals["llm-foon"]["causes"] == json({{"precondition", 4}}));
  CHECK(totals["offline"]["runs"] == 1);  // deterministic: one run
  CHECK(contains(read_file(folder / "results" / "results.md"), "| llm-foon | 0/2 | 0% | - | precondition 4 |\n"));
  CHECK(std::filesystem::exists(folder / "results/transcripts/beef_stir_fry-llm-foon-2.json"));
}

TEST_CASE("experiment: a failing endpoint ends it with exit 4, the failed run's transcript written, no table") {
  const auto folder = test::scratch_folder("llm_experiment_endpoint");
  const auto recipes = recipe_folder(folder, {"beef_stir_fry"});
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::error(500, "the model is loading"));
  auto result = experiment(folder, server, recipes, "--retries 0");
  INFO(result.output);
  CHECK(result.exit_code == 4);
  CHECK(contains(result.output, "the model is loading"));
  CHECK_FALSE(std::filesystem::exists(folder / "results" / "results.md"));
  CHECK_FALSE(std::filesystem::exists(folder / "results" / "results.json"));
  const json transcript = json::parse(read_file(folder / "results/transcripts/beef_stir_fry-llm-only-1.json"));
  REQUIRE(transcript["rounds"].size() == 1);
  CHECK(contains(transcript["rounds"][0]["error"].get<std::string>(), "the model is loading"));
}

TEST_CASE("experiment: a recipe the kitchen cannot hold is refused before any request") {
  const auto folder = test::scratch_folder("llm_experiment_bad_recipe");
  const auto recipes = recipe_folder(folder, {"beef_stir_fry"});
  std::filesystem::create_directories(recipes / "wok_dish");
  test::write_scratch_file("llm_experiment_bad_recipe/recipes/wok_dish/targets.json",
                           R"({"recipe": "wok_dish", "title": "Wok", "scenes": [{"subtitle": "Wok on the stove",
                               "start": 0, "end": 5, "relevant": true, "targets": [{"object": "wok", "place": "stove"}]}]})");
  OpenAiTestServer server;
  auto result = experiment(folder, server, recipes);
  INFO(result.output);
  CHECK(result.exit_code == 2);
  CHECK(contains(result.output, "wok"));
  CHECK(server.requests().empty());
}

TEST_CASE("plan --planner llm --no-repair: endless wrong plans end at the round limit with exit 4, the transcript and nothing merged") {
  const auto folder = test::scratch_folder("llm_plan_round_limit");
  test::ScriptedPlan wrong_hand = test::beef_stir_fry_plan();
  wrong_hand[1].arguments[1] = "Left hand";
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(test::plan_reply(wrong_hand)));
  for (int round = 2; round <= 3; ++round) server.enqueue(OpenAiTestServer::assistant(test::plan_reply(wrong_hand, 1)));
  unsetenv("FOONKB_LLM_API_KEY");
  auto result = test::run_foonkb(folder, "plan --planner llm --llm-url " + server.base_url() +
                                             " --model test-model --max-rounds 3 --no-repair --env " + test::quoted(kKitchen) +
                                             " --targets " + test::quoted(test::targets_file("beef_stir_fry").string()) +
                                             " --out plan.json", (folder / "foonkb.db").string());
  INFO(result.output);
  CHECK(result.exit_code == 4);
  CHECK(server.pending() == 0);
  CHECK(contains(result.output, "round 3: step failed (0 of 9 steps held): Left hand must hold frying pan"));
  CHECK(contains(result.output, "no valid plan after 3 rounds (repair off)"));
  CHECK_FALSE(std::filesystem::exists(folder / "plan.json"));
  CHECK_FALSE(std::filesystem::exists(folder / "foonkb.db"));
  const json transcript = json::parse(read_file(folder / "plan.transcript.json"));
  REQUIRE(transcript["rounds"].size() == 3);
  for (const json& round : transcript["rounds"]) CHECK(round["cause"] == "precondition");
  CHECK(transcript["result"]["solved"] == false);
}
