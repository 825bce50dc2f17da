// OptimalRetrieval: the task tree of minimum total cost, exact on the AND/OR graph. Object nodes are
// OR vertices (made by any one unit), units are AND vertices (need all inputs); Knuth's generalisation
// of Dijkstra's algorithm (superior functions, Knuth 1977) gives every object node in the goal's
// backward cone its least cost from the kitchen: 0 for a kitchen item, else the least over its
// producers of (unit cost + the sum of the unit's input costs).
//
// "Total cost" is that tree cost: an intermediate used twice is counted twice, and so is a unit
// whose several outputs one later unit uses (common in FOON). The robot executes each distinct unit
// once, so what a tree costs to execute (TaskTree::cost, over its distinct units) is at most its
// tree cost. Minimising that execution cost exactly is NP-hard (delete-free planning), so the
// planner keeps, of three executable trees, the one cheapest to execute: Knuth's least-tree-cost
// tree (from LeastCosts, the per-kitchen table); the tree of the same search under set-additive costs (Keyder & Geffner 2008: a unit's cost
// counts every unit below it once), repeated a few rounds with the best tree's units made free so
// that objects prefer units it already runs, on the part of the goal's backward cone that could
// beat the best tree so far; and the greedy tree pruned to what its goal needs.
// Hence optimal is never more expensive than greedy, and exact whenever sharing does not matter.
#pragma once

#include "src/graph/retrieval.h"

namespace foonkb {

class OptimalRetrieval : public RetrievalStrategy {
 public:
  const char* name() const override { return "optimal"; }
  std::optional<TaskTree> solve(const RetrievalProblem& problem) const override;
};

}  // namespace foonkb
