#include <catch2/catch.hpp>

#include "importers/foon_text.h"
#include "importers/video/video_scenes.h"
#include "planner/perception/kitchen_lexicon.h"
#include "planner/perception/lexicon_targets.h"
#include "planner/perception/target_accuracy.h"
#include "planner/perception/universe_preparations.h"
#include "planner/perception/llm_targets.h"
#include "planner/task/offline_planner.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "src/model/text.h"
#include "src/store/store.h"
#include "tests/support/corpus.h"
#include "tests/support/files.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/project_files.h"
#include "tests/support/sample_kitchen.h"
#include "tests/support/scratch.h"
#include "tests/support/video_fixtures.h"

using namespace foonkb;
using test::read_json;

namespace {

struct Kitchen : test::SampleKitchen {
  Lexicon lexicon = perception::kitchen_lexicon(
      Lexicon::load(default_lexicon_path()), task::GroundingMap::load(task::default_grounding_path(), library), environment);
};

const Kitchen& kitchen() {
  static const Kitchen loaded;
  return loaded;
}

// The estimators read the scenes in their scenes.json form.
perception::VideoInput scene_input(const video::VideoScenes& scenes) { return nlohmann::json(scenes).get<perception::VideoInput>(); }

const task::GroundingMap& grounding() {
  static const task::GroundingMap loaded = task::GroundingMap::load(task::default_grounding_path(), kitchen().library);
  return loaded;
}

// The FOON corpus merged into a store and loaded as the universe, once per process.
const Universe& corpus_universe() {
  static const Universe universe = [] {
    const auto files = test::corpus_files(test::corpus_folder());
    Store store = Store::open(test::scratch_folder("perception/corpus") / "kb.db");
    store.transaction([&] {
      for (const auto& file : files) store.merge(read_foon_text(file).recipe);
    });
    return store.universe();
  }();
  return universe;
}

perception::VideoInput sample_scenes(bool ocr, const std::filesystem::path& grids = {}) {
  video::PreprocessSettings settings;
  if (!ocr) settings.subtitle_file = test::data_file("samples/gyudon.srt");
  settings.ocr.language = "jpn";
  settings.grid_folder = grids;
  return scene_input(video::preprocess_video(test::data_file("samples/gyudon.mp4"), settings, kitchen().lexicon));
}

}  // namespace

TEST_CASE("offline estimation grounds the sample's subtitles to the expected targets") {
  const nlohmann::json truth = read_json(test::data_file("samples/gyudon.truth.json"));
  for (const bool ocr : {false, true}) {
    INFO((ocr ? "OCR" : "subtitle file"));
    const auto scenes = sample_scenes(ocr);
    std::vector<std::string> read;
    for (const auto& scene : scenes.scenes) read.push_back(scene.subtitle);
    INFO("subtitles: " << join(read, " | "));
    const auto estimated = perception::LexiconTargetEstimator(kitchen().lexicon, kitchen().environment)
                               .estimate(scenes, "gyudon");
    CHECK(test::targets_by_scene(estimated.targets.to_json()).dump(1) ==
          test::sorted_expected_targets(truth["expected_targets"]).dump(1));
    // The cooking scene without subtitle is noted, not guessed; OCR's misreadings may be noted too
    // ("衣油" for "醤油" reads as oil, which the kitchen lacks).
    INFO(join(estimated.notes, "; "));
    REQUIRE(!estimated.notes.empty());
    CHECK_THAT(estimated.notes[0], Catch::Contains("scene 7") && Catch::Contains("without subtitle"));
    if (!ocr) CHECK(estimated.notes.size() == 1);
    for (size_t i = 1; i < estimated.notes.size(); ++i) CHECK_THAT(estimated.notes[i], Catch::Contains("is not in the kitchen"));
    CHECK(estimated.targets.scenes.size() == truth["scenes"].size());
  }
}

TEST_CASE("the offline targets of the sample are planned with the universe's preparations, and the plan validates") {
  const auto estimated = perception::LexiconTargetEstimator(kitchen().lexicon, kitchen().environment)
                             .estimate(sample_scenes(false), "gyudon");
  const task::Targets targets = task::Targets::parse(estimated.targets.to_json(), "estimated", kitchen().library);
  // The video never shows the onion being cut, and the targets do not say it; the FOON corpus's
  // units put onions into pans and pots chopped.
  const perception::UniversePreparations preparations(corpus_universe(), grounding());
  CHECK(preparations.status_going_in("onion", "frying pan") == "cut");
  CHECK(preparations.status_going_in("beef", "frying pan").empty());  // the corpus's units disagree
  const task::Targets completed = perception::with_preparations(targets, preparations, kitchen().environment, kitchen().library);
  CHECK(completed.scenes[4].targets.at(0).attributes ==
        std::vector<std::pair<std::string, std::string>>{{"place", "frying pan"}, {"status", "cut"}});
  const task::PlanResult result = task::OfflinePlanner(kitchen().world, completed).plan();
  INFO(result.reason);
  REQUIRE(result.solved());
  CHECK(kitchen().validator.validate(result.plan).ok());
  // The plan cuts the onion.
  bool cuts_onion = false;
  for (const auto& step : result.plan.steps)
    if (step.motion == "Cut" && step.argument("object") && *step.argument("object") == "onion") cuts_onion = true;
  CHECK(cuts_onion);
}

TEST_CASE("English subtitles ground too: roles from prepositions") {
  const auto& video = test::generated_video("english");
  video::PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  const auto scenes = scene_input(video::preprocess_video(video.video, settings, kitchen().lexicon));
  const auto estimated =
      perception::LexiconTargetEstimator(kitchen().lexicon, kitchen().environment).estimate(scenes, "english");
  const nlohmann::json document = estimated.targets.to_json();
  CHECK(document["scenes"][2]["targets"] == nlohmann::json::parse(R"([{"object":"onion","status":"cut"}])"));
  CHECK(document["scenes"][3]["targets"] ==
        nlohmann::json::parse(R"([{"object":"beef","place":"frying pan","status":"cooked"}])"));
  CHECK(document["scenes"][0]["relevant"] == false);
  CHECK(document["scenes"][1]["targets"].empty());
}

// Recipes of dishes and kitchens no word of the lexicon was written for; their expected targets
// were written by hand from the recipe text before the estimator ran on them.
TEST_CASE("offline estimation of new recipes finds at least 80 percent of the hand-written target states") {
  for (const std::string name : {"miso_soup", "nikujaga", "mushroom_pasta"}) {
    const auto& video = test::generated_video(name);
    const nlohmann::json spec = read_json(test::source_file("tests/support/video_" + name + ".spec.json"));
    const auto environment = task::Environment::load(test::source_file(spec["kitchen"].get<std::string>()), kitchen().library);
    const Lexicon lexicon = perception::kitchen_lexicon(
        Lexicon::load(default_lexicon_path()), task::GroundingMap::load(task::default_grounding_path(), kitchen().library),
        environment);
    for (const bool ocr : {false, true}) {
      INFO(name << (ocr ? ", OCR" : ", subtitle file"));
      video::PreprocessSettings settings;
      if (!ocr) settings.subtitle_file = video.srt;
      settings.ocr.language = video.truth["language"].get<std::string>();
      const auto scenes = scene_input(video::preprocess_video(video.video, settings, lexicon));
      const auto estimated = perception::LexiconTargetEstimator(lexicon, environment).estimate(scenes, name);
      const auto accuracy = perception::target_accuracy(video.truth["expected_targets"], estimated.targets);
      std::vector<std::string> read;
      for (const auto& scene : scenes.scenes) read.push_back(scene.subtitle);
      INFO("subtitles: " << join(read, " | ") << "\nmissed: " << join(accuracy.missed, "; ") << "\nnotes: " << join(estimated.notes, "; "));
      CHECK(accuracy.expected >= 8);
      CHECK(accuracy.recall() >= 0.8);
      // Relevance as the truth has it: title and talk irrelevant, every cooking scene relevant.
      REQUIRE(scenes.scenes.size() == video.truth["scenes"].size());
      for (size_t i = 0; i < scenes.scenes.size(); ++i) CHECK(scenes.scenes[i].relevant == video.truth["scenes"][i]["relevant"]);
    }
  }
}

TEST_CASE("the kitchen lexicon grounds plurals, inflections, synonyms, kinds and Japanese conjugations") {
  const auto environment =
      task::Environment::load(test::source_file("data/samples/kitchens/mushroom_pasta.json"), kitchen().library);
  const Lexicon lexicon = perception::kitchen_lexicon(
      Lexicon::load(default_lexicon_path()), task::GroundingMap::load(task::default_grounding_path(), kitchen().library),
      environment);
  const auto names = [](const std::vector<TermMatch>& matches) {
    std::vector<std::string> result;
    for (const TermMatch& match : matches) result.push_back(match.name);
    return result;
  };
  // A grounding-map synonym of a kitchen object, a plural, a past participle.
  CHECK(names(lexicon.objects("Warm the skillet, then the chopped mushrooms")) == std::vector<std::string>{"frying pan", "mushroom"});
  CHECK(names(lexicon.actions("Warm the skillet, then the chopped mushrooms")) == std::vector<std::string>{"Cook", "Cut"});
  // A motion label of the grounding map that no general verb lists.
  CHECK(names(lexicon.actions("Melt it")) == std::vector<std::string>{"Cook"});
  // Japanese verbs in their conjugations, a する verb.
  CHECK(names(lexicon.actions("にんにくを刻んで")) == std::vector<std::string>{"Cut"});
  CHECK(names(lexicon.actions("パスタを加えて加熱しました")) == std::vector<std::string>{"Place", "Cook"});
  CHECK(names(lexicon.actions("今日はパスタを作ります")).empty());
  // An object word is not a verb: "cream" is a motion label of the map, and a food.
  CHECK(names(lexicon.actions("Add the cream")) == std::vector<std::string>{"Place"});
  // A general word for what the kitchen holds: "meat" is the kitchen's beef, "soy sauce" its seasoning.
  const auto beef = perception::kitchen_objects_for("meat", kitchen().lexicon, kitchen().environment);
  REQUIRE(beef.size() == 1);
  CHECK(beef[0]->name == "beef");
  const auto seasoning = perception::kitchen_objects_for("soy sauce", kitchen().lexicon, kitchen().environment);
  REQUIRE(seasoning.size() == 1);
  CHECK(seasoning[0]->name == "seasoning");
  CHECK(perception::kitchen_objects_for("salmon", kitchen().lexicon, kitchen().environment).empty());
}

TEST_CASE("LLM target estimation: grid image and subtitles in the request, malformed replies refused") {
  const auto& video = test::generated_video("english");
  const auto folder = test::scratch_folder("video/llm_targets");
  video::PreprocessSettings settings;
  settings.subtitle_file = video.srt;
  settings.grid_folder = folder;
  const auto scenes = scene_input(video::preprocess_video(video.video, settings, kitchen().lexicon));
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
