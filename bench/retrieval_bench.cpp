// Task-tree retrieval speed: for the corpus ($FOON_CORPUS_DIR, else ./data/foon) and the synthetic
// universes x10, x100, x1000 (bench/synthetic_corpus.h), the universe is merged into a fresh
// database, loaded once (timed: store load, graph build, default kitchen, the least-cost table that
// optimal reads), and then retrieval is timed alone for every recipe's tagged goal with the default
// kitchen, both strategies: p50, p99 and max per goal. Universes with more goals than --sample are timed on an evenly spread sample
// that also steps through the corpus recipes (see bench_universe).
// One line per figure; peak memory (getrusage) after each universe. With --keep the databases stay
// in the work folder and later runs reuse them (a database is renamed into place only when complete).
//   retrieval_bench [--largest 1000] [--sample 2000] [--work DIR] [--keep]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/corpus_files.h"
#include "bench/measure.h"
#include "bench/synthetic_corpus.h"
#include "importers/recipe_reader.h"
#include "src/graph/retrieval.h"
#include "src/model/error.h"
#include "src/store/store.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

void bench_universe(const std::vector<Recipe>& corpus, size_t copies, size_t sample, const std::filesystem::path& work,
                    bool keep) {
  const std::string name = "x" + std::to_string(copies);
  const std::filesystem::path database = work / ("retrieval-" + name + ".db");
  if (!keep || !std::filesystem::exists(database)) {
    const std::filesystem::path partial = database.string() + ".partial";
    remove_database(database);
    remove_database(partial);
    {
      Store store = Store::open(partial);
      const std::set<std::string> shared = bench::shared_labels(corpus, 10);
      store.transaction([&] {
        for (size_t k = 0; k < copies; ++k)
          for (const Recipe& recipe : bench::synthetic_copy(corpus, shared, k)) store.merge(recipe);
      });
    }
    std::filesystem::rename(partial, database);
  }

  auto start = Clock::now();
  Store store = Store::open(database);
  const Universe universe = store.universe();
  const double load = seconds_since(start);
  start = Clock::now();
  const UniverseGraph graph(universe);
  const double graph_build = seconds_since(start);
  start = Clock::now();
  const AvailableObjects kitchen = AvailableObjects::recipe_starts(graph);
  const double kitchen_build = seconds_since(start);
  std::printf("%s universe load: %zu units, %zu object nodes, %zu recipes in %.3f s\n", name.c_str(),
              universe.units.size(), universe.objects.size(), universe.recipes.size(), load);
  std::printf("%s graph build: %zu vertices, %zu edges in %.3f s\n", name.c_str(), size_t{boost::num_vertices(graph.graph())},
              size_t{boost::num_edges(graph.graph())}, graph_build);
  std::printf("%s default kitchen: %zu object nodes in %.3f s\n", name.c_str(), kitchen.objects().size(), kitchen_build);

  std::vector<size_t> goals;
  for (const UniverseRecipe& recipe : universe.recipes)
    for (const RecipeGoal& goal : recipe.goals) goals.push_back(goal.object);
  const size_t all_goals = goals.size();
  if (goals.size() > sample) {
    std::vector<size_t> spread;
    // The goals come copy by copy, so a stride that is a multiple of the corpus size would time one
    // recipe in many copies; moving one goal further at each step goes through the recipes too.
    for (size_t i = 0; i < sample; ++i) spread.push_back(goals[(i * goals.size() / sample + i) % goals.size()]);
    goals = std::move(spread);
  }
  const UnitCosts costs;
  start = Clock::now();
  const LeastCosts least_costs(graph, kitchen, costs);
  std::printf("%s least-cost table (default kitchen, unit costs): %.3f s\n", name.c_str(), seconds_since(start));
  for (const char* strategy_name : {"greedy", "optimal"}) {
    const auto strategy = make_retrieval_strategy(strategy_name);
    std::vector<double> milliseconds;
    size_t units = 0, no_tree = 0;
    for (size_t goal : goals) {
      const auto begin = Clock::now();
      try {
        units += retrieve_task_tree(graph, kitchen, costs, {goal}, *strategy, &least_costs).units.size();
      } catch (const Error&) {
        ++no_tree;
      }
      milliseconds.push_back(seconds_since(begin) * 1e3);
    }
    std::printf("%s retrieval %s: p50 %.3f ms, p99 %.3f ms, max %.3f ms over %zu of %zu goals (%zu units, %zu without tree)\n",
                name.c_str(), strategy_name, percentile(milliseconds, 0.5), percentile(milliseconds, 0.99),
                percentile(milliseconds, 1.0), goals.size(), all_goals, units, no_tree);
  }
  std::printf("%s peak memory so far: %.1f MiB\n", name.c_str(), peak_mebibytes());
  if (!keep) remove_database(database);
}

}  // namespace

int main(int argc, char** argv) {
  size_t largest = 1000, sample = 2000;
  bool keep = false;
  std::filesystem::path work = std::filesystem::temp_directory_path();
  CLI::App app("Task-tree retrieval speed on the corpus and synthetic universes");
  app.add_option("--largest", largest, "largest synthetic multiple of the corpus (1, 10, 100, 1000)");
  app.add_option("--sample", sample, "goals timed per universe at most");
  app.add_option("--work", work, "folder for the benchmark databases");
  app.add_flag("--keep", keep, "keep the databases and reuse those already in the work folder");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(work);
  std::filesystem::path corpus = "data/foon";
  if (const char* folder = std::getenv("FOON_CORPUS_DIR"); folder && *folder) corpus = folder;
  if (!std::filesystem::is_directory(corpus)) {
    std::fprintf(stderr, "retrieval_bench: no corpus at %s (set FOON_CORPUS_DIR or run from the project root)\n",
                 corpus.c_str());
    return 1;
  }
  try {
    const std::vector<Recipe> recipes = read_corpus(corpus);
    std::printf("corpus: %zu recipes from %s\n", recipes.size(), corpus.c_str());
    for (size_t copies : {size_t{1}, size_t{10}, size_t{100}, size_t{1000}})
      if (copies <= largest) bench_universe(recipes, copies, sample, work, keep);
  } catch (const Error& error) {
    std::fprintf(stderr, "retrieval_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
