// The grounding map (data/grounding.json) and the forms table (data/forms.json): every motion and
// state label of the FOON-111 corpus ($FOON_CORPUS_DIR) has a decision, hand-checked examples, and
// a map naming a robot motion nobody has is refused.
#include <catch2/catch.hpp>

#include <array>
#include <iostream>
#include <set>

#include "importers/foon_text.h"
#include "planner/task/grounding.h"
#include "planner/task/json_input.h"
#include "planner/task/physical_form.h"
#include "src/model/error.h"
#include "tests/support/corpus.h"
#include "tests/support/project_files.h"

using namespace foonkb;
using namespace foonkb::task;

namespace {


struct Maps {
  MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  GroundingMap grounding = GroundingMap::load(test::data_file("grounding.json"), library);
  FormTable forms = FormTable::load(test::data_file("forms.json"));
};

State state(std::string label, std::string related = "", std::vector<std::string> ingredients = {}) {
  return State{std::move(label), std::move(ingredients), std::move(related)};
}

// The corpus's motion labels, and its states by label and shape, each with the first file:line it is on.
struct CorpusLabels {
  std::map<std::string, std::string> motions;
  std::map<std::string, int> motion_units;  // label -> units with it
  std::map<std::string, std::pair<State, std::string>> states;  // "label|shape" -> example
  std::set<std::string> objects;
};

CorpusLabels corpus_labels(const std::filesystem::path& folder) {
  CorpusLabels labels;
  for (const auto& file : test::corpus_files(folder)) {
    const Recipe recipe = read_foon_text(file).recipe;
    for (const UnitOccurrence& occurrence : recipe.units) {
      const std::string where = file.filename().string() + ":" + std::to_string(occurrence.span.line);
      labels.motions.emplace(occurrence.unit.motion, where);
      labels.motion_units[occurrence.unit.motion]++;
      for (const auto* side : {&occurrence.unit.inputs, &occurrence.unit.outputs})
        for (const UnitObject& object : *side) {
          labels.objects.insert(object.node.label);
          for (const State& s : object.node.states) {
            const char* shape = !s.related.empty() ? "related" : !s.ingredients.empty() ? "ingredients" : "bare";
            labels.states.emplace(s.label + "|" + shape, std::pair{s, where});
          }
        }
    }
  }
  return labels;
}

}  // namespace

TEST_CASE("every motion and state label of the corpus has a grounding") {
  const auto folder = test::corpus_folder();
  Maps maps;
  const CorpusLabels labels = corpus_labels(folder);
  REQUIRE(labels.motions.size() > 100);
  REQUIRE(labels.states.size() > 140);
  std::vector<std::string> undecided;
  for (const auto& [motion, where] : labels.motions)
    if (!maps.grounding.ground_motion(motion)) undecided.push_back("motion '" + motion + "' (" + where + ")");
  for (const auto& [key, example] : labels.states)
    if (!maps.grounding.ground_state(example.first))
      undecided.push_back("state '" + key + "' (" + example.second + ")");
  INFO("labels without a decision:\n" << [&] {
    std::string text;
    for (const std::string& label : undecided) text += "  " + label + "\n";
    return text;
  }());
  CHECK(undecided.empty());
}

// How the corpus's labels are decided; run by name ("[.figures]") to print the figures.
TEST_CASE("grounding figures over the corpus", "[.figures]") {
  const auto folder = test::corpus_folder();
  Maps maps;
  const CorpusLabels labels = corpus_labels(folder);
  // Labels and units: the robot's with today's library, the human's until a planned motion exists, the human's.
  int by_entry = 0, by_rule = 0;
  std::array<int, 3> label_counts{}, unit_counts{};
  for (const auto& [motion, where] : labels.motions) {
    const std::optional<MotionGrounding> grounding = maps.grounding.ground_motion(motion);
    REQUIRE(grounding);
    (grounding->decision == Decision::Entry ? by_entry : by_rule)++;
    const int kind = grounding->by_robot() ? 0 : !grounding->planned_motion.empty() ? 1 : 2;
    label_counts[kind]++;
    unit_counts[kind] += labels.motion_units.at(motion);
  }
  std::cout << "motion labels " << labels.motions.size() << ": by entry " << by_entry << ", by rule " << by_rule
            << "; robot " << label_counts[0] << ", planned motion " << label_counts[1] << ", human " << label_counts[2]
            << "; units robot " << unit_counts[0] << ", planned motion " << unit_counts[1] << ", human "
            << unit_counts[2] << "\n";
  int state_entry = 0, state_rule = 0, ignored = 0;
  for (const auto& [key, example] : labels.states) {
    const std::optional<StateGrounding> grounding = maps.grounding.ground_state(example.first);
    REQUIRE(grounding);
    (grounding->decision == Decision::Entry ? state_entry : state_rule)++;
    ignored += grounding->ignored();
  }
  std::cout << "state labels by shape " << labels.states.size() << ": by entry " << state_entry << ", by rule "
            << state_rule << "; ignored " << ignored << "\n";
  std::map<FormSource, int> sources;
  std::map<PhysicalForm, int> forms;
  for (const std::string& object : labels.objects) {
    const FormLookup lookup = maps.forms.lookup(object);
    sources[lookup.source]++;
    forms[lookup.form]++;
  }
  std::cout << "object labels " << labels.objects.size() << ": by entry " << sources[FormSource::Entry]
            << ", by head noun " << sources[FormSource::HeadNoun] << ", default " << sources[FormSource::Default] << ";";
  for (const auto& [form, count] : forms) std::cout << " " << form_name(form) << " " << count;
  std::cout << "\n";
  CHECK(by_entry + by_rule == static_cast<int>(labels.motions.size()));
}

TEST_CASE("motions ground to the library's motions or to the human with the reason") {
  Maps maps;
  auto robot = [&](const char* label) {
    const std::optional<MotionGrounding> grounding = maps.grounding.ground_motion(label);
    REQUIRE(grounding);
    return grounding->robot_motions;
  };
  using Motions = std::vector<std::string>;
  CHECK(robot("pour") == Motions{"Pour"});
  CHECK(robot("Chop") == Motions{"Cut"});
  CHECK(robot("pick-and-place") == Motions{"Place"});
  CHECK(robot("fry") == Motions{"Cook"});
  CHECK(robot("whisk") == Motions{"Mix"});
  // Rules: a bundle's '*', "A and B", a head verb.
  const std::optional<MotionGrounding> bundle = maps.grounding.ground_motion("mix*");
  REQUIRE(bundle);
  CHECK(bundle->robot_motions == Motions{"Mix"});
  CHECK(bundle->decision == Decision::Rule);
  CHECK(robot("pour and cut") == Motions{"Pour", "Cut"});
  CHECK(robot("cut open") == Motions{"Cut"});
  CHECK(maps.grounding.ground_motion("cook and stir")->decision == Decision::Entry);

  const std::optional<MotionGrounding> grate = maps.grounding.ground_motion("grate");
  REQUIRE(grate);
  CHECK_FALSE(grate->by_robot());
  CHECK_THAT(grate->human_reason, Catch::Contains("grater"));
  CHECK(grate->planned_motion.empty());
  const std::optional<MotionGrounding> mash = maps.grounding.ground_motion("mix and mash*");
  REQUIRE(mash);
  CHECK_FALSE(mash->by_robot());
  CHECK_THAT(mash->human_reason, Catch::StartsWith("mash: "));
  CHECK_FALSE(maps.grounding.ground_motion("levitate"));
}

TEST_CASE("a planned motion the library lacks is the human's until the library has it") {
  MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  REQUIRE(library.find_motion("Peel"));
  REQUIRE_FALSE(library.find_motion("Juggle"));
  const std::string map = R"({"format": "foonkb-grounding/1",
    "planned_motions": [{"name": "Juggle", "description": "keep three things in the air"},
                        {"name": "Peel", "description": "peel with a held peeler"}],
    "motions": [{"labels": ["juggle"], "robot": "Juggle"}, {"labels": ["peel"], "robot": "Peel"},
                {"labels": ["slice"], "robot": "cut"}],
    "states": [], "objects": []})";
  const GroundingMap grounding = GroundingMap::parse(nlohmann::json::parse(map), "planned.json", library);
  const std::optional<MotionGrounding> juggle = grounding.ground_motion("juggle");
  REQUIRE(juggle);
  CHECK_FALSE(juggle->by_robot());
  CHECK_THAT(juggle->human_reason, Catch::Contains("has no Juggle motion"));
  CHECK(juggle->planned_motion == "Juggle");
  // Once the library has it, the planned motion is the robot's.
  const std::optional<MotionGrounding> peel = grounding.ground_motion("peel");
  REQUIRE(peel);
  CHECK(peel->robot_motions == std::vector<std::string>{"Peel"});
  CHECK(peel->planned_motion.empty());
  // The library's own spelling of the motion.
  CHECK(grounding.ground_motion("slice")->robot_motions == std::vector<std::string>{"Cut"});
}

TEST_CASE("a map with an unknown robot motion is refused, naming it and its path") {
  MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  const std::string map = R"({"format": "foonkb-grounding/1",
    "motions": [{"labels": ["pour"], "robot": "Pour"}, {"labels": ["levitate"], "robot": ["Pick", "Levitate"]}],
    "states": [], "objects": []})";
  try {
    GroundingMap::parse(nlohmann::json::parse(map), "bad_grounding.json", library);
    FAIL("the map was accepted");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == "bad_grounding.json");
    CHECK(error.where().field == "/motions/1/robot/1");
    CHECK_THAT(error.message(), Catch::Contains("'Levitate'"));
  }
}

TEST_CASE("a map is refused when a label has two decisions or a field is wrong") {
  MotionLibrary library = MotionLibrary::load(test::motion_library_file());
  auto error_of = [&](const std::string& map) {
    try {
      GroundingMap::parse(nlohmann::json::parse(map), "g.json", library);
    } catch (const Error& error) {
      CHECK(error.kind() == ErrorKind::BadInput);
      return std::string(error.where().field) + " " + error.message();
    }
    return std::string("accepted");
  };
  CHECK(error_of(R"({"format": "foonkb-grounding/1", "motions": [{"labels": ["pour"], "robot": "Pour"},
    {"labels": ["pour "], "human": "the human pours it"}], "states": [], "objects": []})") ==
        "/motions/1/labels/0 'pour' has a motion grounding already at /motions/0/labels/0");
  CHECK(error_of(R"({"format": "foonkb-grounding/1", "motions": [], "objects": [],
    "states": [{"labels": ["on"], "attribute": "power", "value": "on"},
               {"labels": ["on"], "when": "related", "attribute": "place", "value_from": "objects"}]})") ==
        "/states/1/labels/0 'on' has a state grounding for this shape already at /states/0");
  CHECK(error_of(R"({"format": "foonkb-grounding/1", "motions": [], "objects": [],
    "states": [{"labels": ["runny"], "attribute": "form", "value": "runny"}]})")
            .starts_with("/states/0/value "));
  CHECK(error_of(R"({"format": "foonkb-grounding/1", "motions": [], "states": [],
    "objects": [{"label": "pan", "synonyms": ["skillet"]}, {"label": "skillet", "synonyms": ["frying pan"]}]})") ==
        "/objects/1/label 'skillet' is in a synonym group already at /objects/0/synonyms/0");
  // The schema: a motion entry says robot or human, not both.
  CHECK(error_of(R"({"format": "foonkb-grounding/1", "motions": [{"labels": ["pour"], "robot": "Pour",
    "human": "or the human does"}], "states": [], "objects": []})")
            .starts_with("/motions/0"));
}

TEST_CASE("states ground to attributes and values, by their shape") {
  Maps maps;
  auto grounded = [&](const State& s) {
    const std::optional<StateGrounding> grounding = maps.grounding.ground_state(s);
    REQUIRE(grounding);
    return std::pair{grounding->attribute, grounding->values};
  };
  using Values = std::vector<std::string>;
  using Grounded = std::pair<std::string, Values>;
  CHECK(grounded(state("chopped")) == Grounded{"status", {"cut"}});
  CHECK(grounded(state("sliced")) == Grounded{"status", {"cut"}});
  CHECK(grounded(state("diced")) == Grounded{"status", {"cut"}});
  CHECK(grounded(state("whisked")) == Grounded{"status", {"mixed"}});
  CHECK(grounded(state("in", "bowl")) == Grounded{"place", {"bowl"}});
  CHECK(grounded(state("on", "skillet")) == Grounded{"place", {"frying pan"}});
  CHECK(grounded(state("on")) == Grounded{"power", {"on"}});
  CHECK(grounded(state("contains", "", {"onion", "green onions"})) == Grounded{"contents", {"onion", "scallion"}});
  CHECK(grounded(state("contains")) == Grounded{"contents", {"empty"}});
  CHECK(grounded(state("empty")) == Grounded{"contents", {"empty"}});
  CHECK(grounded(state("melted")) == Grounded{"form", {"liquid"}});
  // Rules: a parenthesis, a word of degree, the first and the last word.
  CHECK(grounded(state("off (ready)")) == Grounded{"power", {"off"}});
  const std::optional<StateGrounding> partly = maps.grounding.ground_state(state("partly cooked"));
  REQUIRE(partly);
  CHECK(partly->decision == Decision::Rule);
  CHECK(partly->values == Values{"cooked"});
  CHECK(grounded(state("half-peeled")) == Grounded{"status", {"peeled"}});
  CHECK(grounded(state("cut in pieces")) == Grounded{"status", {"cut"}});
  CHECK(grounded(state("finely minced")) == Grounded{"status", {"cut"}});

  const std::optional<StateGrounding> clean = maps.grounding.ground_state(state("clean"));
  REQUIRE(clean);
  CHECK(clean->ignored());
  CHECK_THAT(clean->ignored_reason, Catch::Contains("cleanliness"));
  CHECK_FALSE(maps.grounding.ground_state(state("in")));  // "in" with no place says nothing
}

TEST_CASE("object synonyms meet in one label") {
  Maps maps;
  CHECK(maps.grounding.canonical_object("skillet") == "frying pan");
  CHECK(maps.grounding.canonical_object("Pan") == "frying pan");
  CHECK(maps.grounding.canonical_object("frying pan") == "frying pan");
  CHECK(maps.grounding.canonical_object("skillets") == "frying pan");
  CHECK(maps.grounding.canonical_object("fridge") == "refrigerator");
  CHECK(maps.grounding.canonical_object("  Onion ") == "onion");
}

TEST_CASE("objects get a physical form from their label") {
  Maps maps;
  CHECK(maps.forms.form("water") == PhysicalForm::Liquid);
  CHECK(maps.forms.form("milk") == PhysicalForm::Liquid);
  CHECK(maps.forms.form("soy sauce") == PhysicalForm::Liquid);
  CHECK(maps.forms.form("chicken broth") == PhysicalForm::Liquid);
  CHECK(maps.forms.form("olive oil") == PhysicalForm::Liquid);
  CHECK(maps.forms.form("salt") == PhysicalForm::Powder);
  CHECK(maps.forms.form("brown sugar") == PhysicalForm::Powder);
  CHECK(maps.forms.form("flour") == PhysicalForm::Powder);
  CHECK(maps.forms.form("garlic powder") == PhysicalForm::Powder);
  CHECK(maps.forms.form("butter") == PhysicalForm::Paste);
  CHECK(maps.forms.form("peanut butter") == PhysicalForm::Paste);
  CHECK(maps.forms.form("tomato paste") == PhysicalForm::Paste);
  CHECK(maps.forms.form("miso") == PhysicalForm::Paste);
  CHECK(maps.forms.form("chocolate chips") == PhysicalForm::Granular);
  CHECK(maps.forms.form("onion") == PhysicalForm::Solid);
  CHECK(maps.forms.form("frying pan") == PhysicalForm::Solid);
  // The longest ending with an entry wins over the head noun.
  CHECK(maps.forms.form("sour cream") == PhysicalForm::Paste);
  CHECK(maps.forms.form("heavy cream") == PhysicalForm::Liquid);
  CHECK(maps.forms.form("sweet pepper") == PhysicalForm::Solid);
  CHECK(maps.forms.form("black pepper") == PhysicalForm::Powder);
  const FormLookup head = maps.forms.lookup("garlic butter");
  CHECK(head.source == FormSource::HeadNoun);
  CHECK(head.matched == "butter");
  CHECK(maps.forms.lookup("water").source == FormSource::Entry);
  CHECK(maps.forms.lookup("spatula").source == FormSource::Default);
}

TEST_CASE("a forms table is refused when a label has two forms or a form is unknown") {
  auto error_of = [](const std::string& table) {
    try {
      FormTable::parse(nlohmann::json::parse(table), "forms.json");
    } catch (const Error& error) {
      CHECK(error.kind() == ErrorKind::BadInput);
      CHECK(error.where().file == "forms.json");
      return std::string(error.where().field) + " " + error.message();
    }
    return std::string("accepted");
  };
  CHECK(error_of(R"({"format": "foonkb-forms/1", "default": "solid",
    "forms": {"liquid": ["water"], "paste": ["miso", "water "]}})") ==
        "/forms/paste/1 'water' has a form already at /forms/liquid/0");
  CHECK(error_of(R"({"format": "foonkb-forms/1", "default": "solid", "forms": {"gas": ["steam"]}})") != "accepted");
  CHECK(error_of(R"({"format": "foonkb-forms/1", "default": "fluid", "forms": {}})").starts_with("/default"));
}
