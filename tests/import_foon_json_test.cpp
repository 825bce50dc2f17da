// The FOON JSON reader: plain and lossless forms, in-motion and category tags, errors with JSON path.
#include <catch2/catch.hpp>

#include "importers/foon_json.h"
#include "importers/recipe_reader.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"

using namespace foonkb;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_foon_json(text, "bad.json");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("plain form: node ingredients go to the contains state, the container to an in state") {
  const std::string text = R"([{"input_nodes": [
      {"label": "bowl", "states": ["contains"], "ingredients": ["Jelly", "peanut butter", "jelly"]},
      {"label": "jelly", "states": [], "container": "jar"},
      {"label": "knife", "states": ["clean"], "in_motion": true}],
    "motion_node": "spread",
    "output_nodes": [{"label": "bread", "states": ["sliced"], "ingredients": ["jelly"], "category_tag": 4}]}])";
  ReadResult result = parse_foon_json(text, "plain.json");
  REQUIRE(result.recipe.units.size() == 1);
  FunctionalUnit unit = result.recipe.units[0].unit;
  canonicalize(unit);
  CHECK(object_key(unit.inputs[0].node) == "bowl|contains{jelly,peanut butter}");
  CHECK(object_key(unit.inputs[1].node) == "jelly|in[jar]");
  CHECK(unit.inputs[2].in_motion);
  CHECK_FALSE(unit.inputs[0].in_motion);
  CHECK(object_key(unit.outputs[0].node) == "bread|contains{jelly}|sliced");
  REQUIRE(unit.outputs[0].category_tag);
  CHECK(*unit.outputs[0].category_tag == "4");
}

TEST_CASE("lossless form: each state carries its own ingredients and related object") {
  const std::string text = R"({"units": [{"input_nodes": [
      {"label": "bread", "states": [{"state": "contains", "ingredients": ["jelly"], "related": ""},
                                    {"state": "on", "ingredients": [], "related": "plate"}],
       "ingredients": ["ignored"], "container": "ignored too"}],
    "motion_node": "pick-and-place",
    "output_nodes": [{"label": "sandwich", "states": [{"state": "on", "related": "plate"}], "category_tag": "7"}]}]})";
  ReadResult result = parse_foon_json(text, "lossless.json");
  REQUIRE(result.recipe.units.size() == 1);
  FunctionalUnit unit = result.recipe.units[0].unit;
  canonicalize(unit);
  CHECK(object_key(unit.inputs[0].node) == "bread|contains{jelly}|on[plate]");
  CHECK(object_key(unit.outputs[0].node) == "sandwich|on[plate]");
}

TEST_CASE("JSON errors name the file and the JSON path") {
  CHECK(error_of("[{") .find("bad.json:1: not valid JSON: parse error at line 1, column 3") == 0);
  CHECK(error_of("{}") == "bad.json: /: expected a list of functional units");
  CHECK(error_of(R"([{"input_nodes": [], "output_nodes": []}])") == "bad.json: /0/motion_node: expected a string");
  CHECK(error_of(R"([{"input_nodes": [{"label": 3}], "motion_node": "cut", "output_nodes": []}])") ==
        "bad.json: /0/input_nodes/0/label: expected a string");
  CHECK(error_of(R"([{"input_nodes": [], "motion_node": "cut", "output_nodes": [{"label": "a", "states": [1]}]}])") ==
        "bad.json: /0/output_nodes/0/states/0: expected a state: a string or {\"state\", \"ingredients\", \"related\"}");
  CHECK(error_of(R"([{"input_nodes": [], "motion_node": "cut", "output_nodes": [{"label": "a", "in_motion": "yes"}]}])") ==
        "bad.json: /0/output_nodes/0/in_motion: expected true or false");
  CHECK(error_of(R"([{"motion_node": "cut", "output_nodes": []}])") == "bad.json: /0/input_nodes: expected a list of object nodes");
}

TEST_CASE("a JSON unit without outputs is skipped, bad units can be skipped too") {
  const std::string text = R"([{"input_nodes": [{"label": "a"}], "motion_node": "cut", "output_nodes": []},
    {"input_nodes": [{"label": "a"}], "motion_node": 5, "output_nodes": [{"label": "b"}]},
    {"input_nodes": [{"label": "a"}], "motion_node": "cut", "output_nodes": [{"label": "b"}]}])";
  ReadResult result = parse_foon_json(text, "s.json", ReadOptions{true});
  CHECK(result.recipe.units.size() == 1);
  REQUIRE(result.skipped_units.size() == 2);
  CHECK(result.skipped_units[0] == "s.json: /0: unit has no output objects");
  CHECK(result.skipped_units[1] == "s.json: /1/motion_node: expected a string");
}

TEST_CASE("read_recipe_file picks the reader by extension") {
  const auto folder = test::scratch_folder("import_json_files");
  const auto json = test::write_file(folder / "one.json", R"([{"input_nodes": [{"label": "a"}], "motion_node": "cut", "output_nodes": [{"label": "b"}]}])");
  ReadResult result = read_recipe_file(json);
  CHECK(result.recipe.source.kind == "foon-json");
  CHECK(result.recipe.source.name == "one");
  CHECK(result.recipe.units.size() == 1);
  const auto other = test::write_file(folder / "one.csv", "a,b\n");
  try {
    read_recipe_file(other);
    FAIL("a .csv file was read");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(std::string(error.what()).find("one.csv: unknown recipe format '.csv'") != std::string::npos);
  }
}
