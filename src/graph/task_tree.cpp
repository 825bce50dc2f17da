#include "src/graph/task_tree.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <utility>
#include <unordered_map>
#include <unordered_set>

#include "src/graph/state_syntax.h"
#include "src/model/error.h"

namespace foonkb {

TaskTree make_task_tree(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs,
                        std::string strategy, size_t goal, std::vector<size_t> units) {
  const Universe& universe = graph.universe();
  TaskTree tree{std::move(strategy), goal, std::move(units)};
  std::unordered_set<size_t> made, taken;
  for (size_t step = 0; step < tree.units.size(); ++step) {
    const UniverseUnit& unit = universe.units[tree.units[step]];
    for (const UnitEdge& input : unit.inputs) {
      if (made.contains(input.object)) continue;
      if (!kitchen.has(input.object))
        throw Error(ErrorKind::Failed, "retrieval produced a unit whose input \"" +
                                           object_text(universe.objects[input.object]) +
                                           "\" is neither in the kitchen nor made earlier",
                    Location{.step = static_cast<int>(step)});
      if (taken.insert(input.object).second) tree.from_kitchen.push_back(input.object);
    }
    for (const UnitEdge& output : unit.outputs) made.insert(output.object);
    tree.cost += costs.of(unit.motion);
  }
  if (!made.contains(goal) && !kitchen.has(goal))
    throw Error(ErrorKind::Failed, "retrieval produced a tree that does not make \"" +
                                       object_text(universe.objects[goal]) + "\"");
  std::sort(tree.from_kitchen.begin(), tree.from_kitchen.end());
  return tree;
}

std::vector<size_t> needed_units(const Universe& universe, const AvailableObjects& kitchen, size_t goal,
                                 const std::vector<size_t>& units) {
  std::unordered_map<size_t, size_t> first_maker;  // object -> position in `units`
  for (size_t position = 0; position < units.size(); ++position)
    for (const UnitEdge& output : universe.units[units[position]].outputs) first_maker.emplace(output.object, position);
  std::vector<char> needed(units.size(), 0);
  std::vector<size_t> pending{goal};
  while (!pending.empty()) {
    const size_t object = pending.back();
    pending.pop_back();
    if (kitchen.has(object)) continue;
    auto maker = first_maker.find(object);
    if (maker == first_maker.end() || needed[maker->second]) continue;
    needed[maker->second] = 1;
    for (const UnitEdge& input : universe.units[units[maker->second]].inputs) pending.push_back(input.object);
  }
  std::vector<size_t> result;
  for (size_t position = 0; position < units.size(); ++position)
    if (needed[position]) result.push_back(units[position]);
  return result;
}

std::vector<size_t> in_cooking_order(const Universe& universe, const AvailableObjects& kitchen,
                                     const std::vector<size_t>& units) {
  // Where each unit first occurs in the recipes: (recipe, position); units no recipe holds go last.
  using Rank = std::pair<size_t, size_t>;
  const Rank unranked{std::numeric_limits<size_t>::max(), std::numeric_limits<size_t>::max()};
  std::unordered_map<size_t, Rank> rank;
  for (size_t unit : units) rank.emplace(unit, unranked);
  for (size_t r = 0; r < universe.recipes.size(); ++r)
    for (size_t position = 0; position < universe.recipes[r].units.size(); ++position)
      if (auto found = rank.find(universe.recipes[r].units[position]); found != rank.end() && found->second == unranked)
        found->second = {r, position};

  // The dependencies of the given order: a unit waits for the first earlier unit making each input.
  std::unordered_map<size_t, size_t> first_maker;  // object -> position in `units`
  std::vector<std::vector<size_t>> waiting(units.size());
  std::vector<size_t> blockers(units.size(), 0);
  for (size_t position = 0; position < units.size(); ++position) {
    std::unordered_set<size_t> makers;
    for (const UnitEdge& input : universe.units[units[position]].inputs) {
      if (kitchen.has(input.object)) continue;
      if (auto maker = first_maker.find(input.object); maker != first_maker.end() && makers.insert(maker->second).second) {
        waiting[maker->second].push_back(position);
        ++blockers[position];
      }
    }
    for (const UnitEdge& output : universe.units[units[position]].outputs) first_maker.emplace(output.object, position);
  }

  // Kahn's algorithm, the free unit that ranks first going next (ties: the given order).
  using Entry = std::pair<Rank, size_t>;  // rank, position in `units`
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> free;
  for (size_t position = 0; position < units.size(); ++position)
    if (blockers[position] == 0) free.push({rank[units[position]], position});
  std::vector<size_t> ordered;
  while (!free.empty()) {
    const size_t position = free.top().second;
    free.pop();
    ordered.push_back(units[position]);
    for (size_t next : waiting[position])
      if (--blockers[next] == 0) free.push({rank[units[next]], next});
  }
  return ordered;
}

}  // namespace foonkb
