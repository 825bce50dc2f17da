#include <catch2/catch.hpp>
#include <filesystem>

#include "src/graph/available_objects.h"
#include "src/graph/state_syntax.h"
#include "src/graph/unit_costs.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// Runs `read` and returns the BadInput error it throws.
template <class Read>
Error bad_input(Read read) {
  try {
    read();
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    return error;
  }
  FAIL("expected a BadInput error");
  throw;
}

}  // namespace

TEST_CASE("the state syntax of the command line") {
  State state = parse_state(" Contains{peanut butter , Jelly,, jelly} ");
  CHECK(state.label == "contains");
  CHECK(state.ingredients == std::vector<std::string>{"jelly", "peanut butter"});
  CHECK(state.related.empty());
  state = parse_state("on[plate, large]");
  CHECK(state.label == "on");
  CHECK(state.related == "plate, large");
  state = parse_state("contains{rice} [bowl]");
  CHECK(state.ingredients == std::vector<std::string>{"rice"});
  CHECK(state.related == "bowl");
  CHECK(state_text(state) == "contains{rice}[bowl]");
  CHECK(parse_state("sliced").label == "sliced");
  for (const char* bad : {"", "{jelly}", "contains{jelly", "on[plate", "on[plate] extra", "sliced}"})
    CHECK(bad_input([&] { parse_state(bad, Location{.field = "--state"}); }).where().field == "--state");
}

TEST_CASE("a kitchen file lists object nodes with states in either form") {
  const auto path = write_scratch_file("kitchen.json", R"({"objects": [
      {"label": "Bread", "states": ["sliced"]},
      {"label": "jar", "states": [{"state": "contains", "ingredients": ["jelly"]}]},
      {"label": "bowl", "states": [{"state": "in", "related": "cupboard"}]},
      {"label": "spoon"}]})");
  const std::vector<ObjectNode> items = read_kitchen_file(path);
  REQUIRE(items.size() == 4);
  CHECK(object_key(items[0]) == object_key(object("bread | sliced")));
  CHECK(object_key(items[1]) == object_key(object("jar | contains{jelly}")));
  CHECK(object_key(items[2]) == object_key(object("bowl | in[cupboard]")));
  CHECK(items[3].states.empty());
  CHECK(read_kitchen_file(write_scratch_file("list.json", R"([{"label": "spoon", "states": []}])")).size() == 1);
}

TEST_CASE("a bad kitchen file names the file and the JSON path") {
  Error error = bad_input([] { read_kitchen_file(write_scratch_file("bad1.json", R"({"objects": [{"label": "a"}, {"states": []}]})")); });
  CHECK_THAT(error.where().file, Catch::EndsWith("bad1.json"));
  CHECK(error.where().field == "/objects/1");
  error = bad_input([] { read_kitchen_file(write_scratch_file("bad2.json", R"({"objects": [{"label": "a", "states": ["on[x"]}]})")); });
  CHECK(error.where().field == "/objects/0/states/0");
  error = bad_input([] { read_kitchen_file(write_scratch_file("bad3.json", R"([{"label": "a", "states": [{"state": "in", "related": 3}]}])")); });
  CHECK(error.where().field == "/0/states/0/related");
  error = bad_input([] { read_kitchen_file(write_scratch_file("bad4.json", "{not json")); });
  CHECK_THAT(error.message(), Catch::Contains("not valid JSON"));
  try {
    read_kitchen_file(scratch_path("missing.json"));
    FAIL("no error");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::NotFound);
    CHECK_THAT(error.what(), Catch::EndsWith("missing.json: cannot read the kitchen file: No such file or directory"));
  }
}

TEST_CASE("a costs file gives per-motion costs") {
  const UnitCosts costs = UnitCosts::read_file(write_scratch_file("costs.json", R"({"default": 2, "motions": {"Pick-and-Place": 0.5}})"));
  CHECK(costs.of("pick-and-place") == 0.5);
  CHECK(costs.of("spread") == 2);
  CHECK(bad_input([] { UnitCosts::read_file(write_scratch_file("c1.json", R"({"motions": {"cut": -1}})")); }).where().field == "/motions/cut");
  CHECK(bad_input([] { UnitCosts::read_file(write_scratch_file("c2.json", R"({"default": "x"})")); }).where().field == "/default");
  CHECK(bad_input([] { UnitCosts::read_file(write_scratch_file("c3.json", R"({"speed": 1})")); }).where().field == "/speed");
}

TEST_CASE("the default kitchen is what each recipe uses before it makes it") {
  // Recipe 1 makes "bowl | contains{salt}" from salt; recipe 2 starts from it.
  Universe universe = universe_of(recipe("one", {
      unit("pour", {"bowl | empty", "salt | in[shaker]"}, {"bowl | contains{salt}"}),
      unit("pour", {"bowl | contains{salt}", "water"}, {"bowl | contains{salt, water}"}),
  }));
  const Universe second = universe_of(recipe("two", {unit("stir", {"bowl | contains{salt}", "*spoon"}, {"bowl | contains{salt} | stirred"})}));
  // Append the second recipe to the first universe by hand (indices into the merged vectors).
  UniverseRecipe two = second.recipes[0];
  const size_t unit_offset = universe.units.size();
  for (UniverseUnit unit : second.units) {
    for (auto* side : {&unit.inputs, &unit.outputs})
      for (UnitEdge& edge : *side) {
        const std::string key = object_key(second.objects[edge.object]);
        auto found = std::find_if(universe.objects.begin(), universe.objects.end(),
                                  [&](const ObjectNode& node) { return object_key(node) == key; });
        if (found == universe.objects.end()) {
          universe.objects.push_back(second.objects[edge.object]);
          universe.object_ids.push_back(0);
          found = universe.objects.end() - 1;
        }
        edge.object = static_cast<size_t>(found - universe.objects.begin());
      }
    universe.units.push_back(unit);
  }
  for (size_t& unit : two.units) unit += unit_offset;
  universe.recipes.push_back(two);

  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = AvailableObjects::recipe_starts(graph);
  std::vector<std::string> starts;
  for (size_t object : kitchen.objects()) starts.push_back(object_text(universe.objects[object]));
  std::sort(starts.begin(), starts.end());
  CHECK(starts == std::vector<std::string>{"bowl contains{salt}", "bowl empty", "salt in[shaker]", "spoon", "water"});
}

TEST_CASE("kitchen items the universe does not hold are kept as unknown") {
  const Universe universe = universe_of(recipe("r", {unit("cut", {"bread"}, {"bread | sliced"})}));
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen(graph, {object("bread"), object("bread | toasted")});
  CHECK(kitchen.objects() == std::vector<size_t>{index_of(universe, "bread")});
  REQUIRE(kitchen.unknown().size() == 1);
  CHECK(object_text(kitchen.unknown()[0]) == "bread toasted");
}
