#include <catch2/catch.hpp>

#include <fstream>

#include "importers/video/video_scenes.h"
#include "planner/perception/lexicon_targets.h"
#include "planner/perception/llm_targets.h"
#include "planner/task/offline_planner.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;

namespace {

const std::filesystem::path source = FOONKB_SOURCE_DIR;

struct Kitchen {
  task::MotionLibrary library = task::MotionLibrary::load(task::default_motion_library_path());
  task::Environment environment = task::Environment::load(source / "data/environments/dual_ur3e.json", library);
  video::Lexicon lexicon = video::Lexicon::load(video::default_lexicon_path());
};

const Kitchen& kitchen() {
  static const Kitchen loaded;
  return loaded;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream input(file);
  return nlohmann::json::parse(input);
}

video::VideoScenes sample_scenes(bool ocr, const std::filesystem::path& grids = {}) {
  video::PreprocessSettings settings;
  if (!ocr) settings.subtitle_file = source / "data/samples/gyudon.srt";
  settings.ocr.language = "jpn";
  settings.grid_folder = grids;
  return video::preprocess_video(source / "data/samples/gyudon.mp4", settings, kitchen().lexicon);
}

}  // namespace

TEST_CASE("offline estimation grounds the sample's subtitles to the expected targets") {
  const nlohmann::json truth = read_json(source / "data/samples/gyudon.truth.json");
  for (const bool ocr : {false, true}) {
    INFO((ocr ? "OCR" : "subtitle file"));
    const auto estimated = perception::LexiconTargetEstimator(kitchen().lexicon, kitchen().environment)
                               .estimate(sample_scenes(ocr), "gyudon");
    CHECK(test::targets_by_scene(estimated.targets.to_json()).dump(1) ==
          test::sorted_expected_targets(truth["expected_targets"]).dump(1));
    // The cooking scene without subtitle is noted, not guessed.
    REQUIRE(estimated.notes.size() == 1);
    CHECK_THAT(estimated.notes[0], Catch::Contains("scene 7") && Catch::Contains("without subtitle"));
    CHECK(estimated.targets.scenes.size() == truth["scenes"].size());
  }
}

TEST_CASE("the offline targets of the sample are planned, and the plan validates") {
  const auto estimated = perception::LexiconTargetEstimator(kitchen().lexicon, kitchen().environment)
                             .estimate(sample_scenes(false), "gyudon");
  const task::Targets targets = task::Targets::parse(estimated.targets.to_json(), "estimated", kitchen().library);
  const task::World world(kitchen().library, kitchen().environment);
  const task::PlanResult result = task::OfflinePlanner(world, targets).plan();
  INFO(result.reason);
  REQUIRE(result.solved());
  CHECK(task::Validator(world).validate(result.plan).ok());
  // The video never shows the onion being cut; the plan cuts it.
  bool cuts_onion = false;
  for (const auto& step : result.plan.steps)
    if (step.motion == "Cut" && step.argument("object") && *step.argument("object") == "onion") cuts_onion = true;
  CHECK(cuts_onion);
}

TEST_CASE("English subtitles ground too: roles from prepositions") {
  const auto& video = test::generated_video("english");
  video::PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  const auto scenes = video::preprocess_video(video.video, settings, kitchen().lexicon);
  const auto estimated =
      perception::LexiconTargetEstimator(kitchen().lexicon, kitchen().environment).estimate(scenes, "english");
  const nlohmann::json document = estimated.targets.to_json();
  CHECK(document["scenes"][2]["targets"] == nlohmann::json::parse(R"([{"object":"onion","status":"cut"}])"));
  CHECK(document["scenes"][3]["targets"] ==
        nlohmann::json::parse(R"([{"object":"beef","place":"frying pan","status":"cooked"}])"));
  CHECK(document["scenes"][0]["relevant"] == false);
  CHECK(document["scenes"][1]["targets"].empty());
}

TEST_CASE("LLM target estimation: grid image and subtitles in the request, malformed replies refused") {
  const auto& video = test::generated_video("english");
  const auto folder = test::video_scratch_folder("llm_targets");
  video::PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  settings.grid_folder = folder;
  const auto scenes = video::preprocess_video(video.video, settings, kitchen().lexicon);
  // Relevant scenes: 3 (cut), 4 (cook), 5 (no subtitle), 6 (pour).
  test::OpenAiTestServer server;
  server.enqueue(test::OpenAiTestServer::assistant("Sure! The onion is cut."));  // not JSON: refused
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":true,"targets":[{"object":"onion","status":"cut"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(
      R"({"relevant":true,"targets":[{"object":"beef","place":"frying pan","status":"cooked"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(
      R"({"relevant":true,"targets":[{"object":"onion","place":"frying pan"}]})"));
  // Scene 6: an object the kitchen lacks, then a status the library does not declare: refused twice.
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":true,"targets":[{"object":"ketchup","place":"plate"}]})"));
  server.enqueue(test::OpenAiTestServer::assistant(R"({"relevant":true,"targets":[{"object":"seasoning","status":"poured"}]})"));

  llm::ChatSettings chat{server.base_url(), "vision-test"};
  chat.max_retries = 0;
  llm::ChatClient client(chat);
  nlohmann::json transcript;
  perception::LlmTargetEstimator estimator(client, kitchen().library, kitchen().environment, kitchen().lexicon);
  const auto estimated = estimator.estimate(scenes, folder, "english", transcript);
  CHECK(server.pending() == 0);

  const auto requests = server.requests();
  REQUIRE(requests.size() == 6);
  const nlohmann::json first = requests[0].json();
  CHECK(first["model"] == "vision-test");
  CHECK(first["response_format"]["type"] == "json_schema");
  const auto& user = first["messages"][1]["content"];
  std::string text, image;
  for (const auto& part : user) {
    if (part["type"] == "text") text += part["text"].get<std::string>();
    if (part["type"] == "image_url") image = part["image_url"]["url"].get<std::string>();
  }
  CHECK_THAT(text, Catch::Contains("Cut the onion into thin slices"));  // this scene's subtitle
  CHECK_THAT(text, Catch::Contains("Hello everyone"));                  // and its neighbour's
  CHECK_THAT(text, Catch::Contains("frying pan (container)"));          // object attributes
  CHECK_THAT(text, Catch::Contains("Pick:"));                           // allowed actions
  CHECK(image.rfind("data:image/jpeg;base64,/9j/", 0) == 0);            // a JPEG as a data URL
  const auto grid_size = std::filesystem::file_size(folder / scenes.scenes[2].grid);
  CHECK(image.size() - std::string("data:image/jpeg;base64,").size() == 4 * ((grid_size + 2) / 3));
  CHECK_THAT(first["messages"][0]["content"].dump(), Catch::Contains("FOON"));
  // The refusal went back to the model.
  CHECK_THAT(requests[1].body, Catch::Contains("Your reply was refused"));

  const nlohmann::json document = estimated.targets.to_json();
  CHECK(document["scenes"][2]["targets"] == nlohmann::json::parse(R"([{"object":"onion","status":"cut"}])"));
  CHECK(document["scenes"][4]["targets"] == nlohmann::json::parse(R"([{"object":"onion","place":"frying pan"}])"));
  // Scene 6 fell back to the lexicon estimate, with a note.
  CHECK(document["scenes"][5]["targets"].dump().find("ketchup") == std::string::npos);
  CHECK(document["scenes"][5]["targets"].dump().find("poured") == std::string::npos);
  bool noted = false;
  for (const auto& note : estimated.notes) noted = noted || note.find("scene 6: the LLM's replies were refused") != std::string::npos;
  CHECK(noted);

  REQUIRE(transcript.size() == 6);
  CHECK_THAT(transcript[0]["verdict"].get<std::string>(), Catch::Contains("refused") && Catch::Contains("not JSON"));
  CHECK(transcript[1]["verdict"] == "accepted");
  CHECK_THAT(transcript[4]["verdict"].get<std::string>(), Catch::Contains("'ketchup' is not an object of the kitchen"));
  CHECK_THAT(transcript[5]["verdict"].get<std::string>(), Catch::Contains("/targets/0/status"));
  CHECK(transcript.dump().find("base64,/9j/") == std::string::npos);  // images are not copied into transcripts
}

TEST_CASE("a reply that breaks the schema is refused with its JSON path") {
  test::OpenAiTestServer server;
  llm::ChatClient client(llm::ChatSettings{server.base_url(), "m"});
  perception::LlmTargetEstimator estimator(client, kitchen().library, kitchen().environment, kitchen().lexicon);
  bool relevant = false;
  CHECK_THROWS_WITH(estimator.parse_reply(R"({"relevant":"yes","targets":[]})", relevant), Catch::Contains("/relevant"));
  CHECK_THROWS_WITH(estimator.parse_reply(R"({"relevant":true,"targets":[{"object":"onion"}]})", relevant),
                    Catch::Contains("/targets/0"));
  CHECK_THROWS_WITH(estimator.parse_reply(R"({"relevant":true,"targets":[{"object":"onion","place":"moon"}]})", relevant),
                    Catch::Contains("/targets/0/place"));
  const auto targets = estimator.parse_reply(R"({"relevant":true,"targets":[{"object":"Onion","place":"cutting board"}]})", relevant);
  REQUIRE(targets.size() == 1);
  CHECK(targets[0].object == "onion");
  CHECK(relevant);
}
