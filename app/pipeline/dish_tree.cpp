#include "app/pipeline/dish_tree.h"

#include <algorithm>
#include <set>

#include "src/graph/state_syntax.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/text.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

UniverseView UniverseView::read(const std::filesystem::path& database) {
  if (!Store::exists(database))
    throw Error(ErrorKind::NotFound, "no knowledge base here (run foonkb import first)", Location{.file = database.string()});
  UniverseView view;
  view.universe_ = std::make_unique<Universe>(Store::open(database).universe());
  view.graph_ = std::make_unique<UniverseGraph>(*view.universe_);
  return view;
}

std::vector<size_t> foon_recipe_starts(const Universe& universe, const std::vector<size_t>& goals) {
  std::vector<char> start(universe.objects.size(), 0);
  for (const UniverseRecipe& recipe : universe.recipes) {
    if (recipe.kind == "plan" || recipe.kind == "video") continue;
    std::set<size_t> made;
    for (size_t unit : recipe.units) {
      for (const UnitEdge& input : universe.units[unit].inputs)
        if (!made.count(input.object)) start[input.object] = 1;
      for (const UnitEdge& output : universe.units[unit].outputs) made.insert(output.object);
    }
  }
  std::vector<size_t> starts;
  for (size_t object = 0; object < start.size(); ++object)
    if (start[object] && !std::binary_search(goals.begin(), goals.end(), object)) starts.push_back(object);
  return starts;
}

Goal dish_goal(const DishQuery& query) { return parse_goal(query.goal, query.states, query.level); }

std::vector<std::string> closest_labels(const Universe& universe, const std::string& label, size_t count) {
  std::set<std::string> labels;
  for (const ObjectNode& node : universe.objects) labels.insert(node.label);
  struct Candidate {
    bool overlaps;  // one label contains the other
    size_t distance;
    std::string label;
    bool operator<(const Candidate& other) const {
      return std::tie(other.overlaps, distance, label) < std::tie(overlaps, other.distance, other.label);
    }
  };
  std::vector<Candidate> candidates;
  for (const std::string& known : labels)
    candidates.push_back({known.find(label) != std::string::npos || label.find(known) != std::string::npos,
                          edit_distance(to_code_points(known), to_code_points(label)), known});
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::string> closest;
  for (size_t i = 0; i < candidates.size() && i < count; ++i) closest.push_back(candidates[i].label);
  return closest;
}

std::vector<size_t> resolve_goal(const UniverseGraph& graph, const Goal& goal) {
  std::vector<size_t> goals = graph.matching(goal.node, goal.level);
  if (!goals.empty()) return goals;
  std::string message = "the universe has no object node that satisfies the goal \"" + object_text(goal.node) + "\"";
  const std::vector<std::string> closest = closest_labels(graph.universe(), goal.node.label, 5);
  for (size_t i = 0; i < closest.size(); ++i) message += (i ? ", " : "; closest labels: ") + closest[i];
  throw Error(ErrorKind::NotFound, message);
}

TaskTree retrieve_dish_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const DishQuery& query) {
  const std::unique_ptr<RetrievalStrategy> strategy = make_retrieval_strategy(query.strategy);
  const UnitCosts costs = query.costs.empty() ? UnitCosts() : UnitCosts::read_file(query.costs);
  const std::vector<size_t> goals = resolve_goal(graph, dish_goal(query));
  return retrieve_task_tree(graph, kitchen, costs, goals, *strategy);
}

}  // namespace foonkb::pipeline
