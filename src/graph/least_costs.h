// LeastCosts: what making each object node costs at least, for one kitchen and one cost table,
// over the whole universe. Two forward passes of Knuth's generalisation of Dijkstra (superior
// functions, Knuth 1977), from the kitchen items (cost 0) through every unit whose inputs are all
// reachable:
//   tree cost  - the least over its producers of (unit cost + the sum of the inputs' tree costs),
//                with the producer that gives it: following producers from an object gives its
//                least-tree-cost tree;
//   lower bound - the same with the largest input instead of the sum (h_max): no executable tree
//                that makes the object costs less to run, since its units include a chain from the
//                kitchen to the object.
// Built once per kitchen and cost table (linear in the universe, up to a log factor); a query then
// costs what its tree and its cheaper alternatives cost, not what the universe does.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "src/graph/flat_lists.h"
#include "src/graph/available_objects.h"
#include "src/graph/unit_costs.h"
#include "src/graph/universe_graph.h"

namespace foonkb {

class LeastCosts {
 public:
  static constexpr uint32_t kNoUnit = std::numeric_limits<uint32_t>::max();

  LeastCosts(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs);

  // Infinite for an object no tree makes from the kitchen; 0 for a kitchen item.
  double tree_cost(size_t object) const { return tree_cost_[object]; }
  double lower_bound(size_t object) const { return lower_bound_[object]; }
  bool reachable(size_t object) const { return tree_cost_[object] != kUnreachable; }
  // The unit of the object's least-tree-cost tree; kNoUnit for a kitchen item or an unreachable object.
  uint32_t producer(size_t object) const { return producer_[object]; }
  // Units fire in this order in the tree-cost pass, each after its inputs: sorting a tree's units
  // by it gives an executable order. kNoUnit for a unit that never fires.
  uint32_t fired_at(size_t unit) const { return fired_at_[unit]; }
  // The unit's cost from the cost table, looked up once here rather than per query.
  double unit_cost(size_t unit) const { return unit_cost_[unit]; }
  // What the unit offers its outputs: its cost plus the sum (tree cost) or the largest (lower bound)
  // of its inputs' values; infinite for a unit that never fires.
  double unit_tree_cost(size_t unit) const { return unit_tree_cost_[unit]; }
  double unit_lower_bound(size_t unit) const { return unit_lower_bound_[unit]; }
  // The units that make the object and fire, by ascending tree cost, ties in ascending unit index:
  // a query that wants an object's few cheapest ways reads the front of this list only.
  std::span<const uint32_t> cheapest_ways(size_t object) const { return ways_.of(object); }

 private:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  std::vector<double> unit_cost_, tree_cost_, lower_bound_, unit_tree_cost_, unit_lower_bound_;
  std::vector<uint32_t> producer_, fired_at_;
  FlatLists ways_;
};

}  // namespace foonkb
