// OptimalRetrieval: the task tree of minimum total cost, exact on the AND/OR graph. Object nodes are
// OR vertices (made by any one unit), units are AND vertices (need all inputs); Knuth's generalisation
// of Dijkstra's algorithm (superior functions, Knuth 1977) gives every object node in the goal's
// backward cone its least cost from the kitchen: 0 for a kitchen item, else the least over its
// producers of (unit cost + the sum of the unit's input costs).
//
// "Total cost" is that tree cost: an intermediate used twice is counted twice. The robot executes
// each distinct unit once, so the cost of the returned tree (TaskTree::cost, its distinct units) is
// at most the tree cost. Minimising the distinct-unit cost exactly is NP-hard in general
// (delete-free planning); the planner therefore also considers the greedy tree, pruned to the units
// the goal needs, and returns whichever has the smaller distinct cost, so that optimal is never
// larger than greedy.
#pragma once

#include "src/graph/retrieval.h"

namespace foonkb {

class OptimalRetrieval : public RetrievalStrategy {
 public:
  const char* name() const override { return "optimal"; }
  std::optional<TaskTree> solve(const RetrievalProblem& problem) const override;
};

}  // namespace foonkb
