// The task tree of a dish, as the cook and kitchen use cases retrieve it: the goal read from a label
// and states, the universe read from the knowledge base, and the tree retrieved for a kitchen.
// A goal the universe lacks is Error(NotFound) naming the closest labels it has.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "src/graph/retrieval.h"
#include "src/graph/universe_graph.h"
#include "src/model/universe.h"

namespace foonkb::pipeline {

// What to make and how to retrieve it, as the tree command takes it.
struct DishQuery {
  std::string goal;                  // an object label: "sandwich"
  std::vector<std::string> states;   // in the state syntax: "contains{peanut butter, jelly}"
  int level = 3;                     // the reference level the goal is matched at: 2 or 3
  std::string strategy = "optimal";  // greedy or optimal
  std::filesystem::path costs;       // per-motion unit costs; empty: 1 per unit
};

// The universe and its graph, read once (the graph refers to the universe, so both live here).
class UniverseView {
 public:
  // Error(NotFound) when there is no database at `database`.
  static UniverseView read(const std::filesystem::path& database);
  const Universe& universe() const { return *universe_; }
  const UniverseGraph& graph() const { return *graph_; }

 private:
  std::unique_ptr<Universe> universe_;
  std::unique_ptr<UniverseGraph> graph_;
};

// The query's goal (canonical). Error(Usage) for an empty label or a state that does not parse.
Goal dish_goal(const DishQuery& query);

// What the recipes start from, as AvailableObjects::recipe_starts, over the recipes of FOON sources
// only: a plan's or a video's robot-level units start from a robot's kitchen (hands, regions), and
// a merged cook script would otherwise hand its own intermediate nodes to the next retrieval.
// `goals` (ascending) are left out: a dish that another recipe starts from is still to be cooked.
std::vector<size_t> foon_recipe_starts(const Universe& universe, const std::vector<size_t>& goals);

// The object nodes satisfying the goal, ascending. Error(NotFound) when there is none, naming up to
// five labels of the universe closest to the goal's.
std::vector<size_t> resolve_goal(const UniverseGraph& graph, const Goal& goal);

// The universe's object labels closest to `label`: those containing it or contained in it first,
// then by edit distance; ties by label. Deterministic.
std::vector<std::string> closest_labels(const Universe& universe, const std::string& label, size_t count);

// The tree that makes the query's goal from `kitchen`. Errors as retrieve_task_tree, and resolve_goal's.
TaskTree retrieve_dish_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const DishQuery& query);

}  // namespace foonkb::pipeline
