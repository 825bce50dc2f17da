// Search: A* over (world state, scenes reached) with the max evaluator as its heuristic.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/task/offline_planner.h"

namespace foonkb::task::offline {

struct Problem;

struct SearchLimits {
  size_t budget = 0;   // states to expand at most
  unsigned bound = 0;  // only plans of fewer actions count (kUnreachable: any length)
  unsigned weight = 1;  // the open list orders by g + weight * h
};

// From `start` (at scene `first`) until scene `last` (indices into Problem::scenes) is reached in
// a state not in `excluded`. prune_dead_ends: cut states from which some later scene is
// unreachable, and break ties by future_cost. Solved, LimitReached or NoPlan; fewest_possible is
// the largest f taken from the open list, or the bound when the search ran out of states: with
// last = all scenes, no plan is shorter.
PlanResult search(const Problem& problem, const WorldState& start, size_t first, size_t last, bool prune_dead_ends,
                  const std::vector<WorldState>& excluded, SearchLimits limits);

}  // namespace foonkb::task::offline
