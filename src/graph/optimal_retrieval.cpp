// The least-tree-cost tree comes from LeastCosts (one forward pass per kitchen). The search for
// trees that share units then runs on a part of the goal's backward cone. Two cuts keep that part
// growing with the trees rather than with the universe:
//  - an admissible bound: a unit that makes an object d units below the goal is in no tree that runs
//    cheaper than d * (least unit cost) + its own cost + the largest lower bound of its inputs, and
//    units whose bound reaches the cheapest tree known are left out;
//  - of the ways to make an object that pass it, the kSharingWays of least tree cost: a shared
//    intermediate can have a producer in every one of a thousand recipes, all as cheap, and the
//    sharing search gains nothing from weighing a thousand equal ways. This cut is a heuristic, like
//    the sharing search itself; the least-tree-cost tree stays exact.
#include "src/graph/optimal_retrieval.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <queue>
#include <utility>

#include "src/graph/flat_lists.h"
#include "src/graph/greedy_retrieval.h"
#include "src/graph/least_costs.h"
#include "src/graph/local_ids.h"

namespace foonkb {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
constexpr int kSharingRounds = 4;
constexpr size_t kSharingWays = 4;

// The backward cone with dense local ids (objects and units numbered in breadth-first order).
struct Cone {
  std::vector<size_t> objects, units;  // local id -> universe index
  LocalIds object_local, unit_local;   // universe index -> local id
  FlatLists inputs, outputs;           // local unit -> local objects
  FlatLists consumers;                 // local object -> local units using it, ascending
  std::vector<double> unit_costs;      // local unit -> its cost (looked up once per query, not per use)

  uint32_t object(size_t index) {
    auto [local, inserted] = object_local.emplace(index);
    if (inserted) objects.push_back(index);
    return local;
  }
};

// Objects are numbered in breadth-first order, which gives each its least depth below the goal.
Cone backward_cone(const RetrievalProblem& problem, const LeastCosts& least, double upper_bound) {
  const UniverseGraph& graph = problem.graph;
  const double least_unit_cost = problem.costs.least();
  Cone cone;
  for (size_t goal : problem.goals) cone.object(goal);
  std::vector<uint32_t> depth(cone.objects.size(), 0);  // per cone object: units between it and the goal
  std::vector<uint32_t> ways;                           // the units kept for the object being expanded
  for (size_t next = 0; next < cone.objects.size(); ++next) {
    const size_t object = cone.objects[next];
    if (problem.kitchen.has(object)) continue;
    const uint32_t unit_depth = depth[next] + 1;
    // The ways to make the object that could beat the bound, the kSharingWays of least tree cost, in
    // producer order as when every way was kept: the sharing search breaks ties by cone numbering.
    ways.clear();
    for (uint32_t unit : least.cheapest_ways(object)) {
      if (ways.size() == kSharingWays) break;
      if (depth[next] * least_unit_cost + least.unit_lower_bound(unit) + 1e-9 < upper_bound) ways.push_back(unit);
    }
    std::sort(ways.begin(), ways.end());
    for (uint32_t unit : ways) {
      if (!cone.unit_local.emplace(unit).second) continue;
      cone.units.push_back(unit);
      cone.unit_costs.push_back(least.unit_cost(unit));
      for (uint32_t input : graph.inputs(unit)) {
        const uint32_t input_local = cone.object(input);
        if (input_local == depth.size()) depth.push_back(unit_depth);
        cone.inputs.items.push_back(input_local);
      }
      cone.inputs.close_list();
    }
  }
  // Outputs outside the cone lead nowhere the goal needs and are not tracked; the cone is complete
  // only now, since an output can join it after its unit was seen.
  for (size_t unit : cone.units) {
    for (uint32_t output : graph.outputs(unit))
      if (auto found = cone.object_local.find(output)) cone.outputs.items.push_back(*found);
    cone.outputs.close_list();
  }
  // Consumers by counting: each object's units in ascending local id.
  std::vector<uint32_t>& offsets = cone.consumers.offsets;
  offsets.assign(cone.objects.size() + 1, 0);
  for (uint32_t input : cone.inputs.items) ++offsets[input + 1];
  for (size_t object = 0; object < cone.objects.size(); ++object) offsets[object + 1] += offsets[object];
  cone.consumers.items.resize(cone.inputs.items.size());
  std::vector<uint32_t> filled(offsets.begin(), offsets.end() - 1);
  for (uint32_t unit = 0; unit < cone.units.size(); ++unit)
    for (uint32_t input : cone.inputs.of(unit)) cone.consumers.items[filled[input]++] = unit;
  return cone;
}

// What a retrieval found: the goal node reached and its units in executable order (universe indices).
using Found = std::optional<std::pair<size_t, std::vector<size_t>>>;

// The set-additive valuation (Keyder & Geffner 2008): a unit offers the set of units below it and
// itself, each counted once, so that sharing is paid for once as when the tree is executed. The set
// is kept sorted and sparse, so combining costs the size of the trees, not of the cone.
struct SharedCost {
  struct Value {
    double cost = 0;
    std::vector<uint32_t> units;  // cone units, sorted, no repeats
  };
  const Cone& cone;
  const std::vector<char>& committed;  // per cone unit: already in the tree being improved, so free
  Value combine(uint32_t unit, const std::vector<const Value*>& inputs) const {
    Value value;
    value.units.push_back(unit);
    for (const Value* input : inputs) {
      const size_t middle = value.units.size();
      value.units.insert(value.units.end(), input->units.begin(), input->units.end());
      std::inplace_merge(value.units.begin(), value.units.begin() + static_cast<std::ptrdiff_t>(middle), value.units.end());
      value.units.erase(std::unique(value.units.begin(), value.units.end()), value.units.end());
    }
    for (uint32_t member : value.units)
      if (!committed[member]) value.cost += cone.unit_costs[member];
    return value;
  }
};

// Best-first over the cone: objects settle in order of least cost; a unit fires once its last input
// settles and offers Valuation::combine to each of its outputs. Returns the settled values, the
// firing order of the units and the goal that settled first.
template <class Valuation>
struct Search {
  std::vector<std::optional<typename Valuation::Value>> value;  // per cone object, once settled
  std::vector<uint32_t> fired_at;                             // per cone unit, kNone when it never fired
  std::optional<uint32_t> reached;
};

template <class Valuation>
Search<Valuation> best_first(const RetrievalProblem& problem, const Cone& cone, const Valuation& valuation) {
  using Value = typename Valuation::Value;
  const size_t object_count = cone.objects.size(), unit_count = cone.units.size();
  Search<Valuation> search{std::vector<std::optional<Value>>(object_count), std::vector<uint32_t>(unit_count, kNone)};
  std::vector<std::optional<Value>> offered(object_count);
  std::vector<uint32_t> waiting(unit_count);
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  uint32_t fired = 0;
  std::vector<const Value*> inputs;  // of the unit firing, kept to reuse its storage

  auto offer = [&](uint32_t object, Value value) {
    if (search.value[object] || (offered[object] && value.cost >= offered[object]->cost)) return;
    frontier.emplace(value.cost, object);
    offered[object] = std::move(value);
  };
  auto fire = [&](uint32_t unit) {
    search.fired_at[unit] = fired++;
    inputs.clear();
    for (uint32_t input : cone.inputs.of(unit)) inputs.push_back(&*search.value[input]);
    const Value value = valuation.combine(unit, inputs);
    for (uint32_t output : cone.outputs.of(unit)) offer(output, value);
  };
  // Kitchen items cost nothing and settle first, in ascending local id as if they were queued; most
  // of a cone's objects are kitchen items, so they are kept out of the heap. No offer can undercut
  // one (costs are not negative), so their entries are never stale.
  std::vector<uint32_t> kitchen;
  for (uint32_t object = 0; object < object_count; ++object)
    if (problem.kitchen.has(cone.objects[object])) {
      kitchen.push_back(object);
      offered[object] = Value{};
    }
  for (uint32_t unit = 0; unit < unit_count; ++unit) {
    waiting[unit] = static_cast<uint32_t>(cone.inputs.of(unit).size());
    if (waiting[unit] == 0) fire(unit);
  }
  const size_t goal_count = problem.goals.size();  // the goals are cone objects 0 .. goal_count-1
  size_t next_kitchen = 0;
  while (next_kitchen < kitchen.size() || !frontier.empty()) {
    Entry next;
    if (next_kitchen < kitchen.size() && (frontier.empty() || Entry{0, kitchen[next_kitchen]} < frontier.top())) {
      next = {0, kitchen[next_kitchen++]};
    } else {
      next = frontier.top();
      frontier.pop();
    }
    const auto [cost, object] = next;
    if (search.value[object] || cost > offered[object]->cost) continue;
    search.value[object] = std::move(offered[object]);
    if (object < goal_count) {
      search.reached = object;
      break;
    }
    for (uint32_t unit : cone.consumers.of(object))
      if (--waiting[unit] == 0) fire(unit);
  }
  return search;
}

// Units in firing order: each fired after all its inputs settled, which is an executable order.
Found in_firing_order(const Cone& cone, uint32_t goal, std::vector<uint32_t> units, const std::vector<uint32_t>& fired_at) {
  std::sort(units.begin(), units.end(), [&](uint32_t a, uint32_t b) { return fired_at[a] < fired_at[b]; });
  std::vector<size_t> result;
  for (uint32_t unit : units) result.push_back(cone.units[unit]);
  return std::pair{cone.objects[goal], std::move(result)};
}

// The least-tree-cost tree: the producers LeastCosts chose, from the goal back to the kitchen, in
// the order they fired there.
std::vector<size_t> least_tree_cost(const LeastCosts& least, size_t goal, const UniverseGraph& graph) {
  std::vector<char> chosen(graph.unit_count(), 0);
  std::vector<size_t> pending{goal}, units;
  while (!pending.empty()) {
    const uint32_t unit = least.producer(pending.back());
    pending.pop_back();
    if (unit == LeastCosts::kNoUnit || chosen[unit]) continue;
    chosen[unit] = 1;
    units.push_back(unit);
    pending.insert(pending.end(), graph.inputs(unit).begin(), graph.inputs(unit).end());
  }
  std::sort(units.begin(), units.end(), [&](size_t a, size_t b) { return least.fired_at(a) < least.fired_at(b); });
  return units;
}

Found least_shared_cost(const RetrievalProblem& problem, const Cone& cone, const std::vector<char>& committed) {
  const Search<SharedCost> search = best_first(problem, cone, SharedCost{cone, committed});
  if (!search.reached) return std::nullopt;
  return in_firing_order(cone, *search.reached, search.value[*search.reached]->units, search.fired_at);
}

}  // namespace

std::optional<TaskTree> OptimalRetrieval::solve(const RetrievalProblem& problem) const {
  std::optional<LeastCosts> own;
  const LeastCosts& least =
      problem.least_costs ? *problem.least_costs : own.emplace(problem.graph, problem.kitchen, problem.costs);
  std::optional<size_t> goal;  // the goal of least tree cost; ties to the lowest index
  for (size_t candidate : problem.goals)
    if (least.reachable(candidate) && (!goal || least.tree_cost(candidate) < least.tree_cost(*goal))) goal = candidate;
  if (!goal) return std::nullopt;
  TaskTree best =
      make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), *goal, least_tree_cost(least, *goal, problem.graph));
  auto keep_cheaper = [&](TaskTree candidate) {
    if (candidate.cost < best.cost) best = std::move(candidate);
  };
  if (auto greedy = GreedyRetrieval().solve(problem))
    keep_cheaper(make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), greedy->goal,
                                needed_units(problem.graph.universe(), problem.kitchen, greedy->goal, greedy->units)));
  // Sharing can make a tree of higher tree cost cheaper to execute (see the header): set-additive
  // costs on the cone of what could beat the best tree so far, then again with that tree's units
  // free, which steers every object towards the units the tree already runs; a few rounds settle it.
  const Cone cone = backward_cone(problem, least, best.cost);
  std::vector<char> committed(cone.units.size(), 0);
  for (int round = 0; round < kSharingRounds; ++round) {
    Found shared = least_shared_cost(problem, cone, committed);
    if (!shared) break;
    const double before = best.cost;
    keep_cheaper(make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), shared->first,
                                std::move(shared->second)));
    if (round > 0 && best.cost >= before) break;
    std::fill(committed.begin(), committed.end(), 0);
    for (size_t unit : best.units)
      if (auto local = cone.unit_local.find(unit)) committed[*local] = 1;
  }
  return best;
}

}  // namespace foonkb
