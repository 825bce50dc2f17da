// `foonkb ingest` end to end through the binary, with a real database file: the committed sample
// video ingested offline, ingested again, and inputs it must refuse without touching the database.
#include <catch2/catch.hpp>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/plan.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/content_hash.h"
#include "src/model/json_schema.h"
#include "src/store/store.h"
#include "tests/support/commands.h"
#include "tests/support/database_dump.h"
#include "tests/support/files.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;
using test::contains;
using test::read_file;
using test::read_json;

namespace {

const std::string environment_option = "--env " + test::quoted(test::environment_file().string());

}  // namespace

TEST_CASE("ingest of the sample video: expected targets, a valid plan, units with the video as source, once") {
  const auto folder = test::scratch_folder("video_ingest_sample");
  std::filesystem::copy_file(test::data_file("samples/gyudon.mp4"), folder / "gyudon.mp4");
  CHECK(std::filesystem::file_size(folder / "gyudon.mp4") <= 2u * 1024 * 1024);
  const nlohmann::json truth = read_json(test::data_file("samples/gyudon.truth.json"));

  const auto first = test::run_foonkb(folder, "--db kb.db ingest gyudon.mp4 --lang jpn " + environment_option);
  INFO(first.output);
  REQUIRE(first.exit_code == 0);
  CHECK(contains(first.output, "frames decoded 690"));
  CHECK(contains(first.output, "scenes found 11, 8 relevant"));
  CHECK(contains(first.output, "validator: every step holds"));

  // The work folder: every stage's value, readable on its own.
  const std::filesystem::path work = folder / "gyudon.mp4.foonkb";
  const nlohmann::json scenes = read_json(work / "scenes.json");
  JsonSchema::load(test::data_file("schemas/scenes.schema.json")).require_valid(scenes, "scenes.json");
  REQUIRE(scenes["scenes"].size() == truth["scenes"].size());
  for (const auto& scene : scenes["scenes"]) CHECK(std::filesystem::exists(work / scene["grid"].get<std::string>()));
  CHECK(test::targets_by_scene(read_json(work / "targets.json")).dump(1) ==
        test::sorted_expected_targets(truth["expected_targets"]).dump(1));

  const auto library = task::MotionLibrary::load(task::default_motion_library_path());
  const auto environment = task::Environment::load(test::environment_file(), library);
  const task::World world(library, environment);
  const task::Plan plan = task::parse_plan_json(read_file(work / "plan.json"), "plan.json", library);
  REQUIRE_FALSE(plan.steps.empty());
  CHECK(task::Validator(world).validate(plan).ok());
  CHECK(std::filesystem::exists(work / "plan.txt"));

  // The knowledge base: one source of kind video, the video's hash and duration, scene spans.
  {
    Store store = Store::open(folder / "kb.db");
    const auto recipes = store.recipes();
    REQUIRE(recipes.size() == 1);
    CHECK(recipes[0].kind == "video");
    CHECK(recipes[0].name == "gyudon");
    CHECK(recipes[0].path == "gyudon.mp4");
    const auto recipe = store.recipe("gyudon");
    REQUIRE(recipe);
    CHECK(recipe->source.content_hash == content_hash(read_file(folder / "gyudon.mp4")));
    const nlohmann::json details = nlohmann::json::parse(recipe->source.details_json);
    CHECK(details["duration"].get<double>() == Approx(23.0));
    CHECK(details["estimator"] == "lexicon");
    REQUIRE(recipe->units.size() == plan.steps.size());
    for (const UnitOccurrence& occurrence : recipe->units) {
      REQUIRE(occurrence.span.start_seconds);
      REQUIRE(occurrence.span.end_seconds);
      // Each unit spans the relevant scene its step was planned for.
      bool in_a_relevant_scene = false;
      for (const auto& scene : truth["scenes"])
        in_a_relevant_scene = in_a_relevant_scene ||
                              (scene["relevant"].get<bool>() &&
                               std::abs(*occurrence.span.start_seconds - scene["start"].get<double>()) <= 0.5 &&
                               std::abs(*occurrence.span.end_seconds - scene["end"].get<double>()) <= 0.5);
      CHECK(in_a_relevant_scene);
    }
    CHECK(store.stats().units > 0);
  }

  const std::string before = test::database_dump(folder / "kb.db");
  const auto second = test::run_foonkb(folder, "--db kb.db ingest gyudon.mp4 --lang jpn " + environment_option);
  INFO(second.output);
  CHECK(second.exit_code == 0);
  CHECK(contains(second.output, "already known, nothing added"));
  CHECK(test::database_dump(folder / "kb.db") == before);
}

TEST_CASE("ingest refuses broken videos, non-videos and videos without subtitles, leaving the database unchanged") {
  const auto folder = test::scratch_folder("video_ingest_refused");
  REQUIRE(test::run_foonkb(folder, "--db kb.db import '" + test::project_recipe("gyudon").string() + "'")
              .exit_code == 0);
  const std::string before = test::database_dump(folder / "kb.db");

  const std::string sample = read_file(test::data_file("samples/gyudon.mp4"));
  test::write_file(folder / "notes.mp4", "this is a text file, not a video\n");
  test::write_file(folder / "truncated.mp4", sample.substr(0, sample.size() * 2 / 5));
  std::string corrupt = sample;
  for (size_t i = 64; i < corrupt.size(); ++i) corrupt[i] = static_cast<char>((i * 7919) & 0xFF);
  test::write_file(folder / "corrupt.mp4", corrupt);
  test::write_file(folder / "bad.srt", "1\n00:00:01,000 --> 00:00:0x,500\n牛肉を入れる\n");
  std::filesystem::copy_file(test::generated_video("silent").video, folder / "silent.mp4");
  std::filesystem::copy_file(test::data_file("samples/gyudon.mp4"), folder / "gyudon.mp4");

  struct Case {
    std::string arguments;
    int exit_code;
    std::vector<std::string> message;
  };
  const std::vector<Case> cases = {
      {"missing.mp4", 3, {"missing.mp4", "no such video file"}},
      {"notes.mp4", 2, {"notes.mp4", "not a video"}},
      {"corrupt.mp4", 2, {"corrupt.mp4"}},
      {"truncated.mp4 --lang jpn", 2, {"truncated.mp4", "truncated", "nothing merged"}},
      {"silent.mp4 --lang eng", 2, {"silent.mp4", "no burned-in subtitle was found", "nothing to plan"}},
      {"gyudon.mp4 --subtitles bad.srt", 2, {"bad.srt:2", "bad end timestamp"}},
  };
  for (const Case& refused : cases) {
    const auto result = test::run_foonkb(folder, "--db kb.db ingest " + refused.arguments + " " + environment_option);
    INFO(refused.arguments << ":\n" << result.output);
    CHECK(result.exit_code == refused.exit_code);
    for (const std::string& part : refused.message) CHECK(contains(result.output, part));
    // FFmpeg's own log lines stay quiet: "[mov,mp4,... @ 0x...] ...", or "[OPENCV:FFMPEG:16] ..." through OpenCV.
    CHECK_FALSE(contains(result.output, " @ 0x"));
    CHECK_FALSE(contains(result.output, "[OPENCV:FFMPEG"));
    CHECK(test::database_dump(folder / "kb.db") == before);
  }
}

TEST_CASE("ingest with an LLM: the loopback server's targets are planned and merged, the transcript kept") {
  const auto folder = test::scratch_folder("video_ingest_llm");
  const auto& video = test::generated_video("english");
  std::filesystem::copy_file(video.video, folder / "english.mp4");
  // The LLM decides every scene's relevance: 1 (title) and 2 (talk) are not; 3 (cut), 4 (cook),
  // 5 (no subtitle) are, 6 (pour) is not; the first reply about scene 3 is refused.
  test::OpenAiTestServer server;
  for (int talk = 0; talk < 2; ++talk) server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":false,"targets":[]})"));
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":true,"targets":[{"object":"onion","status":"chopped"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":true,"targets":[{"object":"onion","status":"cut"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(
      R"({"relevant":true,"targets":[{"object":"beef","place":"frying pan","status":"cooked"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":true,"targets":[{"object":"onion","place":"frying pan"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":false,"targets":[]})"));

  const auto result = test::run_foonkb(folder, "--db kb.db ingest english.mp4 --subtitles '" + video.srt.string() +
                                                      "' --llm-url " + server.base_url() + " --model vision-test " +
                                                      environment_option);
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  CHECK(server.pending() == 0);
  CHECK(contains(result.output, "(LLM vision-test)"));
  const nlohmann::json targets = read_json(folder / "english.mp4.foonkb/targets.json");
  CHECK(targets["scenes"][2]["targets"] == nlohmann::json::parse(R"([{"object":"onion","status":"cut"}])"));
  CHECK(targets["scenes"][5]["relevant"] == false);
  const nlohmann::json transcript = read_json(folder / "english.mp4.foonkb/llm_transcript.json");
  REQUIRE(transcript.size() == 7);
  CHECK(transcript[0]["scene"] == 1);
  CHECK(transcript[0]["verdict"] == "accepted");
  CHECK(targets["scenes"][0]["relevant"] == false);
  CHECK(targets["scenes"][1]["relevant"] == false);
  CHECK_THAT(transcript[2]["verdict"].get<std::string>(), Catch::Contains("refused"));
  CHECK(transcript[3]["verdict"] == "accepted");
  // The prompt's words come from data/prompts/targets.json: role-play, thought process, output
  // format, and the few-shot examples of other kitchens with their replies.
  const nlohmann::json prompt_file = read_json(test::data_file("prompts/targets.json"));
  const nlohmann::json first_request = server.requests()[0].json();
  const std::string system = first_request["messages"][0]["content"].get<std::string>();
  CHECK(contains(system, prompt_file["system"]["role"].get<std::string>()));
  CHECK(contains(system, "4. " + prompt_file["system"]["thought_process"][3].get<std::string>()));
  CHECK(contains(system, prompt_file["system"]["output_format"].get<std::string>()));
  const std::string user = first_request["messages"][1]["content"][0]["text"].get<std::string>();
  REQUIRE(prompt_file["few_shot"].size() >= 2);
  for (const nlohmann::json& example : prompt_file["few_shot"]) {
    CHECK(contains(user, example["reply"].dump()));
    CHECK_FALSE(contains(example["kitchen"].get<std::string>(), "onion"));  // other kitchens
  }
  Store store = Store::open(folder / "kb.db");
  const auto recipe = store.recipe("english");
  REQUIRE(recipe);
  CHECK(recipe->source.kind == "video");
  CHECK(nlohmann::json::parse(recipe->source.details_json)["estimator"] == "llm vision-test");
}

namespace {

// The LLM's relevance and targets for the english video's six scenes: title and talk are not
// relevant; the onion is cut, the beef cooked in the pan, the onion goes in; the last is not.
void enqueue_english_targets(test::OpenAiTestServer& server) {
  for (const char* reply : {R"({"relevant":false,"targets":[]})", R"({"relevant":false,"targets":[]})",
                            R"({"relevant":true,"targets":[{"object":"onion","status":"cut"}]})",
                            R"({"relevant":true,"targets":[{"object":"beef","place":"frying pan","status":"cooked"}]})",
                            R"({"relevant":true,"targets":[{"object":"onion","place":"frying pan"}]})",
                            R"({"relevant":false,"targets":[]})"})
    server.enqueue(test::OpenAiTestServer::assistant(reply));
}

test::CommandResult ingest_with_llm_planner(const std::filesystem::path& folder, const test::OpenAiTestServer& server,
                                            const std::string& extra) {
  const auto& video = test::generated_video("english");
  std::filesystem::copy_file(video.video, folder / "english.mp4");
  return test::run_foonkb(folder, "--db kb.db ingest english.mp4 --subtitles " + test::quoted(video.srt.string()) +
                                      " --llm-url " + server.base_url() + " --model vision-test --planner llm " + extra +
                                      " " + environment_option);
}

}  // namespace

TEST_CASE("ingest --planner llm: endless wrong plans end at the round limit with exit 4, the transcripts kept, nothing merged") {
  const auto folder = test::scratch_folder("video_ingest_llm_planner_limit");
  test::OpenAiTestServer server;
  enqueue_english_targets(server);
  // The onion is in the Left storage, out of the Right hand's reach, every time.
  const std::string wrong =
      R"({"thoughts":"Onion first.","steps":[{"scene":3,"motion":"Pick","arguments":["onion","Right hand","Left storage"]}]})";
  for (int round = 0; round < 2; ++round) server.enqueue(test::OpenAiTestServer::assistant(wrong));
  const auto result = ingest_with_llm_planner(folder, server, "--max-rounds 2 --no-repair");
  INFO(result.output);
  CHECK(result.exit_code == 4);
  CHECK(server.pending() == 0);
  CHECK(contains(result.output, "no valid plan after 2 rounds (repair off)"));
  CHECK(contains(result.output, "nothing merged"));
  CHECK_FALSE(std::filesystem::exists(folder / "kb.db"));
  const auto work = folder / "english.mp4.foonkb";
  CHECK_FALSE(std::filesystem::exists(work / "plan.json"));
  CHECK(read_json(work / "llm_transcript.json").size() == 6);
  const nlohmann::json transcript = read_json(work / "plan_transcript.json");
  REQUIRE(transcript["rounds"].size() == 2);
  for (const auto& round : transcript["rounds"]) {
    CHECK(round["cause"] == "precondition");
    CHECK_THAT(round["failures"][0].get<std::string>(), Catch::Contains("Right hand cannot reach Left storage"));
  }
  // The planner saw the LLM's targets, not the lexicon's.
  const std::string prompt = transcript["rounds"][0]["messages"][1]["content"][0]["text"].get<std::string>();
  CHECK(contains(prompt, "beef: place frying pan, status cooked"));
}

TEST_CASE("ingest --planner llm --llm-mode scene: a conversation per scene, the offline repair after its round limit") {
  const auto folder = test::scratch_folder("video_ingest_llm_planner_scene");
  test::OpenAiTestServer server;
  enqueue_english_targets(server);
  server.enqueue(test::OpenAiTestServer::assistant("First I would slice the onion."));
  const auto result = ingest_with_llm_planner(folder, server, "--llm-mode scene --max-rounds 1");
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  CHECK(server.pending() == 0);
  CHECK(contains(result.output, "repair: the offline planner added"));
  const auto work = folder / "english.mp4.foonkb";
  const nlohmann::json transcript = read_json(work / "plan_transcript.json");
  CHECK(transcript["planner"]["mode"] == "scene");
  REQUIRE(transcript["rounds"].size() == 1);
  CHECK(transcript["rounds"][0]["scene"] == 3);  // scenes 1 and 2 have no targets
  CHECK(transcript["rounds"][0]["verdict"] == "malformed reply");
  CHECK(std::filesystem::exists(work / "plan.json"));
  Store store = Store::open(folder / "kb.db");
  const auto recipe = store.recipe("english");
  REQUIRE(recipe);
  CHECK(nlohmann::json::parse(recipe->source.details_json)["estimator"] == "llm vision-test");
}
