// Task-tree retrieval: given a goal and a kitchen, find units that make the goal from what the
// kitchen has. Strategies sit behind one narrow interface:
//   greedy  - the original FOON retrieval (Paulius et al. 2016), see greedy_retrieval.cpp;
//   optimal - the tree of minimum total cost, exact on the AND/OR graph (Knuth 1977), see
//             optimal_retrieval.cpp.
// Greedy touches only the part of the graph that leads to the goal; optimal also reads a per-kitchen
// table of least costs (LeastCosts), built over the whole universe once and passed in for many queries.
#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "src/graph/least_costs.h"
#include "src/graph/task_tree.h"

namespace foonkb {

struct RetrievalProblem {
  const UniverseGraph& graph;
  const AvailableObjects& kitchen;
  const UnitCosts& costs;
  std::vector<size_t> goals;  // object nodes any of which is the goal, ascending; none in the kitchen
  // For this kitchen and these costs, built once and shared by many queries; optimal builds its own
  // when there is none.
  const LeastCosts* least_costs = nullptr;
};

class RetrievalStrategy {
 public:
  virtual ~RetrievalStrategy() = default;
  virtual const char* name() const = 0;
  // The tree for one of the goals, or nothing when no unit sequence makes any of them.
  virtual std::optional<TaskTree> solve(const RetrievalProblem& problem) const = 0;
};

// "greedy" or "optimal"; anything else is Error(Usage).
std::unique_ptr<RetrievalStrategy> make_retrieval_strategy(std::string_view name);

// Resolves the goal against the universe and runs the strategy. A goal node already in the kitchen
// gives an empty tree. Throws Error(NotFound) when no node satisfies the goal, or when no tree exists:
// then the message names the inputs that the kitchen lacks and no unit makes.
TaskTree retrieve_task_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs,
                            const Goal& goal, const RetrievalStrategy& strategy,
                            const LeastCosts* least_costs = nullptr);
// The same for goal nodes already resolved (ascending object indices).
TaskTree retrieve_task_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs,
                            const std::vector<size_t>& goals, const RetrievalStrategy& strategy,
                            const LeastCosts* least_costs = nullptr);

// The object nodes that some route to `goals` needs but the kitchen lacks and no unit makes, ascending.
std::vector<size_t> missing_inputs(const UniverseGraph& graph, const AvailableObjects& kitchen, const std::vector<size_t>& goals);

}  // namespace foonkb
