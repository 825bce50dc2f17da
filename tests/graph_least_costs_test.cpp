// LeastCosts (the per-kitchen table optimal retrieval reads) on universes small enough to check by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "src/graph/least_costs.h"
#include "src/graph/retrieval.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

AvailableObjects kitchen_of(const UniverseGraph& graph, const std::vector<std::string>& items) {
  std::vector<ObjectNode> nodes;
  for (const std::string& item : items) nodes.push_back(object(item));
  return AvailableObjects(graph, nodes);
}

}  // namespace

TEST_CASE("least costs: tree cost sums the inputs, the lower bound takes the largest, unreachable is infinite") {
  // "cut" makes two outputs that "mix" takes together: its tree cost counts the cut twice (3), while
  // executing it runs two units, which the lower bound (2) does not exceed.
  const Universe universe = universe_of(recipe("salad", {
      unit("cut", {"tomato | whole", "*knife | clean"}, {"tomato | sliced", "knife | dirty"}),
      unit("mix", {"tomato | sliced", "knife | dirty"}, {"salad"}),
      unit("pour", {"dressing | in[jar]"}, {"salad | dressed"}),
  }));
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = kitchen_of(graph, {"tomato | whole", "knife | clean"});
  const LeastCosts least(graph, kitchen, UnitCosts());
  const size_t salad = index_of(universe, "salad"), sliced = index_of(universe, "tomato | sliced");
  CHECK(least.tree_cost(index_of(universe, "tomato | whole")) == 0);
  CHECK(least.producer(index_of(universe, "tomato | whole")) == LeastCosts::kNoUnit);
  CHECK(least.tree_cost(sliced) == 1);
  CHECK(least.producer(sliced) == 0);
  CHECK(least.tree_cost(salad) == 3);
  CHECK(least.lower_bound(salad) == 2);
  CHECK(least.producer(salad) == 1);
  CHECK(least.fired_at(0) < least.fired_at(1));
  const size_t dressed = index_of(universe, "salad | dressed");
  CHECK_FALSE(least.reachable(dressed));
  CHECK(std::isinf(least.lower_bound(dressed)));
  CHECK(least.fired_at(2) == LeastCosts::kNoUnit);
  CHECK(std::isinf(least.unit_tree_cost(2)));
  CHECK(least.cheapest_ways(dressed).empty());
}

TEST_CASE("least costs follow the cost table: an expensive motion loses to a longer cheap way") {
  const Universe universe = universe_of(recipe("detour", {
      unit("pour", {"z"}, {"goal"}),
      unit("cut", {"x"}, {"y"}),
      unit("mix", {"y"}, {"goal"}),
  }));
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = kitchen_of(graph, {"x", "z"});
  const size_t goal = index_of(universe, "goal");
  CHECK(LeastCosts(graph, kitchen, UnitCosts()).producer(goal) == 0);
  const std::filesystem::path path = write_scratch_file("least_costs.json", R"({"default": 1, "motions": {"pour": 5}})");
  const UnitCosts costs = UnitCosts::read_file(path);
  const LeastCosts least(graph, kitchen, costs);
  CHECK(least.producer(goal) == 2);
  CHECK(least.tree_cost(goal) == 2);
  CHECK(least.unit_cost(0) == 5);
  CHECK(least.unit_tree_cost(0) == 5);
  CHECK(least.unit_tree_cost(2) == 2);
  CHECK(least.unit_lower_bound(2) == 2);
  const auto ways = least.cheapest_ways(goal);
  CHECK(std::vector<uint32_t>(ways.begin(), ways.end()) == std::vector<uint32_t>{2, 0});
}

TEST_CASE("optimal retrieval gives the same tree with a shared table as with its own") {
  // A shared intermediate with a producer in every copy, each as cheap: the pruned cone leaves the
  // equal alternatives out and the tree is the first copy's.
  std::vector<UnitOccurrence> units{unit("whip", {"cream | chilled", "*whisk"}, {"cream | whipped"})};
  for (int copy = 0; copy < 20; ++copy) {
    const std::string milk = "milk " + std::to_string(copy);
    units.push_back(unit("pour", {milk}, {milk + " | in[bowl]"}));
    units.push_back(unit("chill", {milk + " | in[bowl]"}, {"cream | chilled"}));
  }
  const Universe universe = universe_of(recipe("copies", std::move(units)));
  const UniverseGraph graph(universe);
  std::vector<std::string> items{"whisk"};
  for (int copy = 0; copy < 20; ++copy) items.push_back("milk " + std::to_string(copy));
  const AvailableObjects kitchen = kitchen_of(graph, items);
  const UnitCosts costs;
  const LeastCosts least(graph, kitchen, costs);
  const auto optimal = make_retrieval_strategy("optimal");
  const Goal goal{object("cream | whipped")};
  const TaskTree shared = retrieve_task_tree(graph, kitchen, costs, goal, *optimal, &least);
  const TaskTree own = retrieve_task_tree(graph, kitchen, costs, goal, *optimal);
  CHECK(shared.units == own.units);
  CHECK(shared.units == std::vector<size_t>{1, 2, 0});
  CHECK(shared.cost == 3);
  CHECK(executable(universe, kitchen.objects(), shared));
}
