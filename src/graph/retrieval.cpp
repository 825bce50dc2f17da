#include "src/graph/retrieval.h"

#include <algorithm>
#include <deque>
#include <unordered_set>

#include "src/graph/greedy_retrieval.h"
#include "src/graph/optimal_retrieval.h"
#include "src/graph/state_syntax.h"
#include "src/model/error.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

constexpr size_t kMissingNamed = 20;  // a message names at most this many missing inputs

std::string level_text(ReferenceLevel level) { return "level " + std::to_string(static_cast<int>(level)); }

}  // namespace

std::unique_ptr<RetrievalStrategy> make_retrieval_strategy(std::string_view name) {
  if (name == "greedy") return std::make_unique<GreedyRetrieval>();
  if (name == "optimal") return std::make_unique<OptimalRetrieval>();
  throw Error(ErrorKind::Usage, "unknown strategy \"" + std::string(name) + "\" (expected greedy or optimal)");
}

std::vector<size_t> missing_inputs(const UniverseGraph& graph, const AvailableObjects& kitchen,
                                   const std::vector<size_t>& goals) {
  std::unordered_set<size_t> seen(goals.begin(), goals.end());
  std::deque<size_t> queue(goals.begin(), goals.end());
  std::vector<size_t> missing;
  while (!queue.empty()) {
    const size_t object = queue.front();
    queue.pop_front();
    if (kitchen.has(object)) continue;
    bool made_by_some_unit = false;
    graph.for_each_producer(object, [&](size_t unit) {
      made_by_some_unit = true;
      for (const UnitEdge& input : graph.universe().units[unit].inputs)
        if (seen.insert(input.object).second) queue.push_back(input.object);
    });
    if (!made_by_some_unit) missing.push_back(object);
  }
  std::sort(missing.begin(), missing.end());
  return missing;
}

TaskTree retrieve_task_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs,
                            const Goal& goal, const RetrievalStrategy& strategy, const LeastCosts* least_costs) {
  std::vector<size_t> goals = graph.matching(goal.node, goal.level);
  if (goals.empty()) {
    // A label no node has is most likely a slip: name the closest label the universe holds.
    std::unordered_set<std::string> seen;
    std::vector<std::string> labels;
    for (const ObjectNode& node : graph.universe().objects)
      if (seen.insert(node.label).second) labels.push_back(node.label);
    const bool label_known = seen.count(goal.node.label) > 0;
    throw Error(ErrorKind::NotFound, "no object node in the universe satisfies the goal \"" + object_text(goal.node) +
                                         "\" at " + level_text(goal.level) +
                                         (label_known ? "" : did_you_mean(goal.node.label, labels)));
  }
  return retrieve_task_tree(graph, kitchen, costs, goals, strategy, least_costs);
}

TaskTree retrieve_task_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs,
                            const std::vector<size_t>& goals, const RetrievalStrategy& strategy,
                            const LeastCosts* least_costs) {
  for (size_t goal : goals)
    if (kitchen.has(goal)) return make_task_tree(graph, kitchen, costs, strategy.name(), goal, {});
  if (auto tree = strategy.solve(RetrievalProblem{graph, kitchen, costs, goals, least_costs})) return std::move(*tree);

  const Universe& universe = graph.universe();
  const std::vector<size_t> missing = missing_inputs(graph, kitchen, goals);
  std::string message = "no task tree makes \"" + object_text(universe.objects[goals.front()]) + "\"";
  if (goals.size() > 1) message += " (or " + std::to_string(goals.size() - 1) + " other matching nodes)";
  if (missing.empty()) {
    message += ": its units depend on each other in a cycle";
  } else {
    message += ": the kitchen lacks and no unit makes ";
    for (size_t i = 0; i < missing.size() && i < kMissingNamed; ++i)
      message += (i ? ", \"" : "\"") + object_text(universe.objects[missing[i]]) + "\"";
    if (missing.size() > kMissingNamed) message += " and " + std::to_string(missing.size() - kMissingNamed) + " more";
  }
  throw Error(ErrorKind::NotFound, message);
}

}  // namespace foonkb
