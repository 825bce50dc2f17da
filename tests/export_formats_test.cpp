#include <catch2/catch.hpp>
#include <boost/graph/graphml.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "exporters/dot_exporter.h"
#include "exporters/foon_json_exporter.h"
#include "exporters/foon_text_exporter.h"
#include "exporters/graphml_exporter.h"
#include "importers/foon_json.h"
#include "importers/foon_text.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// Labels that need escaping in DOT and XML, a tag, in-motion flags and both kinds of state detail.
Recipe awkward_recipe() {
  Recipe result = recipe("awkward", {
      unit("pick-and-place", {"*bread | sliced", "plate | empty"}, {"bread | sliced | on[plate]"}),
      unit("pour \"quickly\"", {"bowl <big> & deep | contains{milk, salt}", "*sauce\\pan | in[stove, left]"},
           {"bowl <big> & deep | contains{milk, salt, sauce} | mixed"}),
  });
  result.units[1].unit.outputs[0].category_tag = "4";
  result.units[0].span.start_raw = "0:53";
  result.units[0].span.end_raw = "0:55";
  return result;
}

}  // namespace

TEST_CASE("DOT output renders with dot -Tsvg") {
  const Universe universe = universe_of(awkward_recipe());
  const std::filesystem::path path = scratch_path("awkward.dot");
  {
    std::ofstream out(path);
    write_dot(out, universe, "a \"quoted\" title");
  }
  const std::string text = read_file(path);
  CHECK_THAT(text, Catch::Contains("shape=ellipse") && Catch::Contains("shape=box"));
  CHECK_THAT(text, Catch::Contains(R"(sauce\\pan\nin[stove, left])"));
  CHECK_THAT(text, Catch::Contains(R"(label="pour \"quickly\"")"));
  CHECK_THAT(text, Catch::Contains("peripheries=2"));
  const CommandResult dot = run_shell("dot -Tsvg " + quoted(path.string()));
  INFO(dot.output);
  CHECK(dot.exit_code == 0);
  const std::string& svg = dot.output;
  CHECK_THAT(svg, Catch::Contains("<svg"));
  CHECK_THAT(svg, Catch::Contains("pour &quot;quickly&quot;") || Catch::Contains("pour \"quickly\""));
}

TEST_CASE("GraphML output reads back with boost::read_graphml") {
  const Universe universe = universe_of(awkward_recipe());
  std::stringstream text;
  write_graphml(text, universe);
  CHECK_THAT(text.str(), Catch::Contains("&lt;big&gt; &amp; deep"));

  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS,
                                      boost::property<boost::vertex_name_t, std::string>>;
  Graph graph;
  std::map<Graph::vertex_descriptor, std::string> kinds, labels, states, ingredients, related, tags;
  std::map<Graph::edge_descriptor, std::string> edge_kinds;
  std::map<Graph::edge_descriptor, bool> in_motion;
  boost::dynamic_properties properties(boost::ignore_other_properties);
  properties.property("kind", boost::make_assoc_property_map(kinds));
  properties.property("label", boost::make_assoc_property_map(labels));
  properties.property("states", boost::make_assoc_property_map(states));
  properties.property("ingredients", boost::make_assoc_property_map(ingredients));
  properties.property("related", boost::make_assoc_property_map(related));
  properties.property("category_tag", boost::make_assoc_property_map(tags));
  properties.property("kind", boost::make_assoc_property_map(edge_kinds));
  properties.property("in_motion", boost::make_assoc_property_map(in_motion));
  boost::read_graphml(text, graph, properties);

  REQUIRE(boost::num_vertices(graph) == universe.objects.size() + universe.units.size());
  CHECK(boost::num_edges(graph) == 6);
  const size_t bowl = index_of(universe, "bowl <big> & deep | contains{milk, salt, sauce} | mixed");
  CHECK(kinds[bowl] == "object");
  CHECK(labels[bowl] == "bowl <big> & deep");
  CHECK(states[bowl] == "contains{milk, salt, sauce}; mixed");
  CHECK(ingredients[bowl] == "milk, salt, sauce");
  CHECK(tags[bowl] == "4");
  const size_t pan = index_of(universe, "sauce\\pan | in[stove, left]");
  CHECK(related[pan] == "stove, left");
  const size_t pour = universe.objects.size() + 1;
  CHECK(kinds[pour] == "motion");
  CHECK(labels[pour] == "pour \"quickly\"");
  size_t inputs = 0, moving = 0;
  for (auto [edge, end] = boost::edges(graph); edge != end; ++edge) {
    inputs += edge_kinds[*edge] == "input";
    moving += in_motion[*edge];
  }
  CHECK(inputs == 4);
  CHECK(moving == 2);
}

TEST_CASE("FOON text output is the dataset format and reads back to the same units") {
  const Recipe original = awkward_recipe();
  std::stringstream text;
  write_foon_text(text, original);
  CHECK_THAT(text.str(), Catch::StartsWith("O0\tbread\t1\nS0\tsliced\nO1\tplate\t0\nS1\tempty\nM0\tpick-and-place\t0:53\t0:55\n"));
  CHECK_THAT(text.str(), Catch::Contains("\tmixed\n") && Catch::Contains("S3\tcontains\t{milk,salt,sauce}\n"));
  CHECK_THAT(text.str(), Catch::Contains("\t0\t4\n"));
  CHECK_THAT(text.str(), Catch::Contains("M1\tpour \"quickly\"\tAssumed\tAssumed\n"));
  const Recipe back = parse_foon_text(text.str(), "awkward.txt").recipe;
  CHECK(unit_keys(back) == unit_keys(original));
  REQUIRE(back.units.size() == 2);
  CHECK(back.units[1].unit.outputs[0].category_tag == std::optional<std::string>("4"));
  CHECK(back.units[0].span.start_raw == "0:53");
}

TEST_CASE("FOON text output keeps the dataset's ids") {
  Recipe original = awkward_recipe();
  original.units[0].unit.inputs[0].node.foon_id = 48;
  original.units[0].unit.inputs[0].node.states[0].foon_id = 117;
  original.units[0].unit.motion_foon_id = 50;
  std::stringstream text;
  write_foon_text(text, original);
  CHECK_THAT(text.str(), Catch::StartsWith("O48\tbread\t1\nS117\tsliced\nO49\tplate\t0\nS118\tempty\nM50\t"));
  CHECK_THAT(text.str(), Catch::Contains("O48\tbread\t0\nS119\ton\t[plate]\nS117\tsliced\n"));  // same label, same id
}

TEST_CASE("FOON JSON output writes states as objects and reads back to the same units") {
  const Recipe original = awkward_recipe();
  std::stringstream text;
  write_foon_json(text, original);
  const nlohmann::json document = nlohmann::json::parse(text.str());
  REQUIRE(document.is_array());
  CHECK(document[0]["motion_node"] == "pick-and-place");
  CHECK(document[0]["input_nodes"][0]["in_motion"] == true);
  CHECK_FALSE(document[0]["input_nodes"][1].contains("in_motion"));
  CHECK(document[1]["input_nodes"][1]["states"][0] ==
        nlohmann::json({{"state", "in"}, {"ingredients", nlohmann::json::array()}, {"related", "stove, left"}}));
  CHECK(document[1]["output_nodes"][0]["category_tag"] == "4");
  const Recipe back = parse_foon_json(text.str(), "awkward.json").recipe;
  CHECK(unit_keys(back) == unit_keys(original));
  REQUIRE(back.units.size() == 2);
  CHECK(back.units[1].unit.outputs[0].category_tag == std::optional<std::string>("4"));
}
