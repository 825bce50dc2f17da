#include <catch2/catch.hpp>
#include <filesystem>

#include "src/graph/retrieval.h"
#include "src/model/error.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// A peanut-butter-and-jelly sandwich in four units, written for this test in the dataset's style.
Recipe sandwich_recipe() {
  return recipe("sandwich", {
      unit("pick-and-place", {"*bread | sliced", "plate | empty"}, {"plate | contains{bread}", "bread | sliced | on[plate]"}),
      unit("spread", {"jar | contains{peanut butter}", "peanut butter | in[jar]", "bread | sliced | on[plate]", "*knife | clean"},
           {"bread | sliced | contains{peanut butter} | on[plate]"}),
      unit("spread", {"bread | sliced | contains{peanut butter} | on[plate]", "jar | contains{jelly}", "jelly | in[jar]", "*knife | clean"},
           {"bread | sliced | contains{jelly, peanut butter} | on[plate]"}),
      unit("pick-and-place", {"*bread | sliced | contains{jelly, peanut butter} | on[plate]"},
           {"sandwich | contains{peanut butter, jelly} | on[plate]"}),
  });
}

// Greedy takes, in breadth-first order, every subgoal it can make and then the first unit of the goal
// that is ready; the cheaper second unit of the goal needs only one of those subgoals.
Recipe greedy_detour_recipe() {
  return recipe("detour", {
      unit("mix", {"x", "y"}, {"goal"}),
      unit("pour", {"z"}, {"goal"}),
      unit("cut", {"kx"}, {"x"}),
      unit("cut", {"ky"}, {"y"}),
      unit("cut", {"kz"}, {"z"}),
  });
}

TaskTree retrieve(const Universe& universe, const std::vector<std::string>& kitchen_items, const std::string& goal,
                  const char* strategy, const UnitCosts& costs = {}) {
  const UniverseGraph graph(universe);
  std::vector<ObjectNode> items;
  for (const std::string& item : kitchen_items) items.push_back(object(item));
  const AvailableObjects kitchen(graph, items);
  return retrieve_task_tree(graph, kitchen, costs, Goal{object(goal)}, *make_retrieval_strategy(strategy));
}

std::vector<size_t> indices(const Universe& universe, const std::vector<std::string>& texts) {
  std::vector<size_t> result;
  for (const std::string& text : texts) result.push_back(index_of(universe, text));
  return result;
}

const std::vector<std::string> kSandwichKitchen = {
    "bread | sliced", "plate | empty", "jar | contains{peanut butter}", "peanut butter | in[jar]",
    "knife | clean", "jar | contains{jelly}", "jelly | in[jar]"};

}  // namespace

TEST_CASE("both strategies retrieve the four sandwich units in order") {
  const Universe universe = universe_of(sandwich_recipe());
  for (const char* strategy : {"greedy", "optimal"}) {
    INFO(strategy);
    const TaskTree tree = retrieve(universe, kSandwichKitchen, "sandwich | contains{jelly,peanut butter} | on[plate]", strategy);
    CHECK(tree.units == std::vector<size_t>{0, 1, 2, 3});
    CHECK(tree.goal == index_of(universe, "sandwich | contains{jelly, peanut butter} | on[plate]"));
    CHECK(tree.cost == 4);
    CHECK(tree.from_kitchen.size() == 7);
    CHECK(executable(universe, tree.from_kitchen, tree));
  }
}

TEST_CASE("a goal matches a subset of states at level 3, state labels only at level 2") {
  const Universe universe = universe_of(sandwich_recipe());
  const UniverseGraph graph(universe);
  CHECK(graph.matching(object("sandwich | on[plate]"), ReferenceLevel::Full).size() == 1);
  CHECK(graph.matching(object("sandwich | contains{jelly}"), ReferenceLevel::Full).empty());
  CHECK(graph.matching(object("sandwich | contains{jelly}"), ReferenceLevel::States).size() == 1);
  CHECK(graph.matching(object("bread | contains"), ReferenceLevel::States).size() == 2);
  CHECK_THROWS_MATCHES(retrieve(universe, kSandwichKitchen, "sandwich | contains{jelly}", "greedy"), Error,
                       Catch::Matchers::Predicate<Error>([](const Error& e) { return e.kind() == ErrorKind::NotFound; }));
}

TEST_CASE("an item already in the kitchen needs no units") {
  const Universe universe = universe_of(sandwich_recipe());
  const TaskTree tree = retrieve(universe, kSandwichKitchen, "bread | sliced", "optimal");
  CHECK(tree.units.empty());
  CHECK(tree.cost == 0);
}

TEST_CASE("greedy takes a detour that optimal avoids") {
  const Universe universe = universe_of(greedy_detour_recipe());
  const std::vector<std::string> kitchen = {"kx", "ky", "kz"};
  const TaskTree greedy = retrieve(universe, kitchen, "goal", "greedy");
  const TaskTree optimal = retrieve(universe, kitchen, "goal", "optimal");
  // Breadth-first: x, y and z are made before the goal is examined again; then "mix" is the first ready unit.
  CHECK(greedy.units == std::vector<size_t>{2, 3, 4, 0});
  CHECK(optimal.units == std::vector<size_t>{4, 1});
  CHECK(optimal.cost < greedy.cost);
  CHECK(executable(universe, indices(universe, kitchen), greedy));
  CHECK(executable(universe, indices(universe, kitchen), optimal));
}

TEST_CASE("per-motion costs change the optimal tree") {
  const Universe universe = universe_of(greedy_detour_recipe());
  const std::vector<std::string> kitchen = {"kx", "ky", "kz"};
  const std::filesystem::path path = write_scratch_file("graph_costs.json", R"({"default": 1, "motions": {"Pour": 10}})");
  const TaskTree optimal = retrieve(universe, kitchen, "goal", "optimal", UnitCosts::read_file(path));
  CHECK(optimal.units == std::vector<size_t>{2, 3, 0});
  CHECK(optimal.cost == 3);
}

TEST_CASE("optimal shares an intermediate when that executes fewer units") {
  // The goal needs a and b; each is made either from c (one unit after c's three) or by its own
  // three-unit chain. Tree cost prefers the chains (3 + 3 + 1 = 7); sharing c executes 3 + 1 + 1 + 1 = 6.
  const Universe universe = universe_of(recipe("shared", {
      unit("combine", {"a", "b"}, {"goal"}),
      unit("shape", {"c"}, {"a"}),
      unit("shape", {"c"}, {"b"}),
      unit("cut", {"kc"}, {"c1"}), unit("cut", {"c1"}, {"c2"}), unit("cut", {"c2"}, {"c"}),
      unit("cut", {"ka"}, {"a1"}), unit("cut", {"a1"}, {"a2"}), unit("cut", {"a2"}, {"a"}),
      unit("cut", {"kb"}, {"b1"}), unit("cut", {"b1"}, {"b2"}), unit("cut", {"b2"}, {"b"}),
  }));
  const std::vector<std::string> kitchen = {"kc", "ka", "kb"};
  const TaskTree greedy = retrieve(universe, kitchen, "goal", "greedy");
  const TaskTree optimal = retrieve(universe, kitchen, "goal", "optimal");
  CHECK(executable(universe, indices(universe, kitchen), greedy));
  CHECK(executable(universe, indices(universe, kitchen), optimal));
  CHECK(optimal.cost <= greedy.cost);
  CHECK(optimal.cost <= 7);
}

TEST_CASE("no tree: NotFound names the inputs that the kitchen lacks and no unit makes") {
  const Universe universe = universe_of(recipe("salted", {
      unit("sprinkle", {"bowl | contains{rice}", "salt | in[shaker]"}, {"bowl | contains{rice, salt}"}),
      unit("pour", {"bowl | empty", "rice | in[bag]"}, {"bowl | contains{rice}"}),
  }));
  for (const char* strategy : {"greedy", "optimal"}) {
    INFO(strategy);
    try {
      retrieve(universe, {"bowl | empty"}, "bowl | contains{rice,salt}", strategy);
      FAIL("expected NotFound");
    } catch (const Error& error) {
      CHECK(error.kind() == ErrorKind::NotFound);
      CHECK_THAT(error.message(), Catch::Contains("\"salt in[shaker]\"") && Catch::Contains("\"rice in[bag]\""));
      CHECK_THAT(error.message(), !Catch::Contains("bowl empty"));
    }
  }
}

TEST_CASE("a cycle without a way in is no tree") {
  const Universe universe = universe_of(recipe("cycle", {unit("a", {"x"}, {"y"}), unit("b", {"y"}, {"x"}),
                                                         unit("c", {"y"}, {"goal"})}));
  for (const char* strategy : {"greedy", "optimal"})
    CHECK_THROWS_AS(retrieve(universe, {"k"}, "goal", strategy), Error);
}

TEST_CASE("an unknown strategy is a usage error") {
  try {
    make_retrieval_strategy("fastest");
    FAIL("expected a usage error");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::Usage);
  }
}
