// Knuth's algorithm on the goal's backward cone: the object nodes from which the goal can be reached
// backwards through producers, cut at kitchen items, and the units producing them. Objects settle in
// order of least cost as in Dijkstra; a unit fires once its last input settles, offering
// (its cost + the sum of its input costs) to each of its outputs. With non-negative costs these are
// superior functions, so an object's cost is final when it settles. The first goal to settle wins.
#include "src/graph/optimal_retrieval.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <unordered_map>

#include "src/graph/greedy_retrieval.h"

namespace foonkb {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// The backward cone with dense local ids (objects and units numbered in breadth-first order).
struct Cone {
  std::vector<size_t> objects, units;                 // local id -> universe index
  std::unordered_map<size_t, uint32_t> object_local;  // universe index -> local id
  std::vector<std::vector<uint32_t>> consumers;       // local object -> local units using it
  std::vector<std::vector<uint32_t>> inputs, outputs;  // local unit -> local objects

  uint32_t object(size_t index) {
    auto [found, inserted] = object_local.emplace(index, static_cast<uint32_t>(objects.size()));
    if (inserted) {
      objects.push_back(index);
      consumers.emplace_back();
    }
    return found->second;
  }
};

Cone backward_cone(const RetrievalProblem& problem) {
  const Universe& universe = problem.graph.universe();
  Cone cone;
  for (size_t goal : problem.goals) cone.object(goal);
  std::unordered_map<size_t, uint32_t> unit_local;
  for (size_t next = 0; next < cone.objects.size(); ++next) {
    const size_t object = cone.objects[next];
    if (problem.kitchen.has(object)) continue;
    problem.graph.for_each_producer(object, [&](size_t unit) {
      auto [found, inserted] = unit_local.emplace(unit, static_cast<uint32_t>(cone.units.size()));
      if (!inserted) return;
      const uint32_t local = found->second;
      cone.units.push_back(unit);
      cone.inputs.emplace_back();
      cone.outputs.emplace_back();
      for (const UnitEdge& input : universe.units[unit].inputs) {
        const uint32_t input_local = cone.object(input.object);
        cone.inputs[local].push_back(input_local);
        cone.consumers[input_local].push_back(local);
      }
    });
  }
  // Outputs outside the cone lead nowhere the goal needs and are not tracked; the cone is complete
  // only now, since an output can join it after its unit was seen.
  for (uint32_t local = 0; local < cone.units.size(); ++local) {
    for (const UnitEdge& output : universe.units[cone.units[local]].outputs)
      if (auto found = cone.object_local.find(output.object); found != cone.object_local.end())
        cone.outputs[local].push_back(found->second);
  }
  return cone;
}

// Knuth's algorithm; returns the universe indices of the chosen units in executable order.
std::optional<std::pair<size_t, std::vector<size_t>>> least_cost_tree(const RetrievalProblem& problem) {
  const Universe& universe = problem.graph.universe();
  Cone cone = backward_cone(problem);
  const size_t object_count = cone.objects.size(), unit_count = cone.units.size();
  std::vector<double> cost(object_count, kUnreached), input_sum(unit_count, 0);
  std::vector<uint32_t> via(object_count, kNone), waiting(unit_count), fired_at(unit_count, kNone);
  std::vector<char> settled(object_count, 0);
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  uint32_t fired = 0;

  auto fire = [&](uint32_t unit) {
    fired_at[unit] = fired++;
    const double total = problem.costs.of(universe.units[cone.units[unit]].motion) + input_sum[unit];
    for (uint32_t output : cone.outputs[unit]) {
      if (settled[output] || total >= cost[output]) continue;
      cost[output] = total;
      via[output] = unit;
      frontier.emplace(total, output);
    }
  };
  for (uint32_t object = 0; object < object_count; ++object)
    if (problem.kitchen.has(cone.objects[object])) {
      cost[object] = 0;
      frontier.emplace(0.0, object);
    }
  for (uint32_t unit = 0; unit < unit_count; ++unit) {
    waiting[unit] = static_cast<uint32_t>(cone.inputs[unit].size());
    if (waiting[unit] == 0) fire(unit);
  }

  const size_t goal_count = problem.goals.size();  // goals are local ids 0 .. goal_count-1
  std::optional<uint32_t> reached;
  while (!frontier.empty()) {
    auto [object_cost, object] = frontier.top();
    frontier.pop();
    if (settled[object] || object_cost > cost[object]) continue;
    settled[object] = 1;
    if (object < goal_count) {
      reached = object;
      break;
    }
    for (uint32_t unit : cone.consumers[object]) {
      input_sum[unit] += object_cost;
      if (--waiting[unit] == 0) fire(unit);
    }
  }
  if (!reached) return std::nullopt;

  // The chosen producers from the goal back to the kitchen; each unit fired after all its inputs'
  // producers, so firing order is an executable order.
  std::vector<char> chosen(unit_count, 0);
  std::vector<uint32_t> pending{*reached}, units;
  while (!pending.empty()) {
    const uint32_t object = pending.back();
    pending.pop_back();
    const uint32_t unit = via[object];
    if (problem.kitchen.has(cone.objects[object]) || chosen[unit]) continue;
    chosen[unit] = 1;
    units.push_back(unit);
    pending.insert(pending.end(), cone.inputs[unit].begin(), cone.inputs[unit].end());
  }
  std::sort(units.begin(), units.end(), [&](uint32_t a, uint32_t b) { return fired_at[a] < fired_at[b]; });
  std::vector<size_t> result;
  for (uint32_t unit : units) result.push_back(cone.units[unit]);
  return std::pair{cone.objects[*reached], std::move(result)};
}

}  // namespace

std::optional<TaskTree> OptimalRetrieval::solve(const RetrievalProblem& problem) const {
  auto least = least_cost_tree(problem);
  if (!least) return std::nullopt;
  TaskTree best = make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), least->first,
                                 std::move(least->second));
  // Sharing can make a tree of higher tree cost cheaper to execute (see the header); the greedy tree,
  // pruned to what its goal needs, is a known executable tree, so it bounds the result.
  if (auto greedy = GreedyRetrieval().solve(problem)) {
    TaskTree pruned = make_task_tree(
        problem.graph, problem.kitchen, problem.costs, name(), greedy->goal,
        needed_units(problem.graph.universe(), problem.kitchen, greedy->goal, greedy->units));
    if (pruned.cost < best.cost) return pruned;
  }
  return best;
}

}  // namespace foonkb
