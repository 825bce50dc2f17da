// TaskTree: what a retrieval returns for a goal. The units run in the order given: each unit's
// inputs are in the kitchen or made by an earlier unit, and the last unit that matters makes the
// goal node. A unit appears once (what one unit makes stays made), so the tree is really a DAG;
// its cost is the sum of its units' costs.
#pragma once

#include <string>
#include <vector>

#include "src/graph/available_objects.h"
#include "src/graph/unit_costs.h"
#include "src/graph/universe_graph.h"
#include "src/model/identity.h"

namespace foonkb {

// What to make: an object node matched at a reference level (level 2 and 3 match a subset of
// states: the node made may have more states than the goal names).
struct Goal {
  ObjectNode node;  // canonical
  ReferenceLevel level = ReferenceLevel::Full;
};

struct TaskTree {
  std::string strategy;
  size_t goal = 0;                   // the object node made (index into Universe::objects)
  std::vector<size_t> units;         // indices into Universe::units, in executable order
  std::vector<size_t> from_kitchen;  // object nodes the units take from the kitchen, ascending
  double cost = 0;                   // sum of the units' costs
};

// Builds the tree for `units` (already in executable order) and checks it: throws Error(Failed)
// if a unit's input is neither in the kitchen nor made earlier, or if the goal is not made.
TaskTree make_task_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs,
                        std::string strategy, size_t goal, std::vector<size_t> units);

// The units of the executable sequence `units` that making `goal` needs, in the same order: each needed
// object comes from the kitchen or from the first unit in the sequence that makes it.
std::vector<size_t> needed_units(const Universe& universe, const AvailableObjects& kitchen, size_t goal,
                                 const std::vector<size_t>& units);

// `units` (in executable order) in the order a cook follows when several are valid: each unit after
// the units that make its inputs (the first maker, as in needed_units), and of the units free to go
// next the one that comes first in the source recipes (the universe's recipes in order, each unit
// at its first occurrence), so that a tree from one recipe keeps that recipe's order.
std::vector<size_t> in_cooking_order(const Universe& universe, const AvailableObjects& kitchen,
                                     const std::vector<size_t>& units);

}  // namespace foonkb
