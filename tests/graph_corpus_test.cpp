// Retrieval over the FOON-111 corpus ($FOON_CORPUS_DIR; skipped when unset, tests/support/skip.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>
#include <vector>

#include "importers/foon_text.h"
#include "src/graph/retrieval.h"
#include "src/graph/state_syntax.h"
#include "src/store/store.h"
#include "tests/support/corpus.h"
#include "tests/support/scratch.h"
#include "tests/support/universes.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

Universe import_universe(const std::string& scratch, const std::vector<std::filesystem::path>& files) {
  Store store = Store::open(scratch_folder(scratch) / "kb.db");
  store.transaction([&] {
    for (const auto& file : files) store.merge(read_foon_text(file).recipe);
  });
  return store.universe();
}

}  // namespace

TEST_CASE("the peanut butter and jelly recipe alone: its four units, in its order") {
  const auto folder = test::corpus_folder();
  const Universe universe = import_universe("pbj", {folder / "0024-peanut_butter_and_jelly.txt"});
  REQUIRE(universe.recipes.size() == 1);
  REQUIRE(universe.recipes[0].units.size() == 4);
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = AvailableObjects::recipe_starts(graph);
  std::vector<std::string> starts;
  for (size_t object : kitchen.objects()) starts.push_back(object_text(universe.objects[object]));
  std::sort(starts.begin(), starts.end());
  CHECK(starts == std::vector<std::string>{"bread sliced", "jar contains{jelly}", "jar contains{peanut butter}",
                                           "jelly in[jar]", "knife clean", "peanut butter in[jar]", "plate empty"});
  const Goal goal{object("sandwich | contains{peanut butter,jelly} | on[plate]")};
  for (const char* strategy : {"greedy", "optimal"}) {
    INFO(strategy);
    const TaskTree tree = retrieve_task_tree(graph, kitchen, UnitCosts(), goal, *make_retrieval_strategy(strategy));
    CHECK(tree.units == universe.recipes[0].units);
    CHECK(object_text(universe.objects[tree.goal]) == "sandwich contains{jelly, peanut butter} on[plate]");
    CHECK(universe.units[tree.units[1]].motion == "spread");
    CHECK(tree.from_kitchen == kitchen.objects());
  }
}

// What the optimal trees of the corpus goals cost (units, in recipe and goal order; 0 for a goal the
// kitchen has). The flat adjacency lists changed speed only; the least-cost table with its pruned
// cone made two trees cheaper (goal 11: 38 -> 35, goal 45: 11 -> 10) and none dearer. A later change
// must say which figures it changes and why.
const std::vector<double> kRecordedOptimalCosts = {
    7, 29, 12, 3, 32, 18, 12, 14, 14, 20, 35, 20, 17, 0, 9, 13, 9, 7, 12, 28, 18, 8, 28, 4, 6,
    31, 31, 23, 19, 11, 15, 11, 11, 11, 20, 7, 18, 19, 19, 20, 20, 17, 16, 5, 10, 13, 20, 17, 8, 6,
    15, 11, 18, 23, 16, 16, 19, 36, 13, 17, 25, 4, 13, 14, 42, 18, 13, 29, 31, 20, 15, 6, 27, 27, 10,
    6, 8, 7, 8, 6, 27, 16, 34, 28, 25, 24, 21, 10, 10, 19, 34, 0, 12, 13, 29, 13, 26, 6, 7, 12};

TEST_CASE("every tagged final product of the corpus: both strategies give an executable tree, optimal no larger") {
  const auto folder = test::corpus_folder();
  const Universe universe = import_universe("corpus-retrieval", test::corpus_files(folder));
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = AvailableObjects::recipe_starts(graph);
  const auto greedy = make_retrieval_strategy("greedy"), optimal = make_retrieval_strategy("optimal");
  size_t goals = 0, smaller = 0, recipe_shorter = 0, greedy_units = 0, optimal_units = 0;
  std::vector<double> optimal_costs;
  for (const UniverseRecipe& recipe : universe.recipes) {
    for (const RecipeGoal& goal : recipe.goals) {
      INFO(recipe.name << ": " << object_text(universe.objects[goal.object]));
      const TaskTree by_greedy = retrieve_task_tree(graph, kitchen, UnitCosts(), {goal.object}, *greedy);
      const TaskTree by_optimal = retrieve_task_tree(graph, kitchen, UnitCosts(), {goal.object}, *optimal);
      CHECK(executable(universe, kitchen.objects(), by_greedy));
      CHECK(executable(universe, kitchen.objects(), by_optimal));
      CHECK(distinct(by_greedy.units).size() == by_greedy.units.size());
      CHECK(distinct(by_optimal.units).size() == by_optimal.units.size());
      CHECK(by_optimal.units.size() <= by_greedy.units.size());
      optimal_costs.push_back(by_optimal.cost);
      // The recipe's own units make its goal too; the least tree cost does not always find as few
      // (see optimal_retrieval.h), and the figure is reported rather than asserted.
      recipe_shorter += distinct(recipe.units).size() < by_optimal.units.size();
      ++goals;
      smaller += by_optimal.units.size() < by_greedy.units.size();
      greedy_units += by_greedy.units.size();
      optimal_units += by_optimal.units.size();
    }
  }
  CHECK(goals == 100);
  CHECK(optimal_costs == kRecordedOptimalCosts);
  std::cout << "corpus retrieval: " << goals << " goals, greedy " << greedy_units << " units, optimal "
            << optimal_units << " units, optimal smaller for " << smaller << ", the recipe's own units fewer than optimal for "
            << recipe_shorter << "\n";
}
