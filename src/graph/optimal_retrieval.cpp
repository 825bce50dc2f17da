// Knuth's algorithm on the goal's backward cone: the object nodes from which the goal can be reached
// backwards through producers, cut at kitchen items and at the depth the greedy tree's cost allows,
// and the units producing them. Objects settle in order of least cost as in Dijkstra; a unit fires
// once its last input settles, offering (its cost + the sum of its input costs) to each of its
// outputs. With non-negative costs these are superior functions, so an object's cost is final when it
// settles. The first goal to settle wins.
#include "src/graph/optimal_retrieval.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <utility>

#include "src/graph/flat_lists.h"
#include "src/graph/greedy_retrieval.h"

namespace foonkb {
namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
constexpr int kSharingRounds = 4;

// Universe index -> dense local id (0, 1, 2... in the order keys arrive), by open addressing: a
// cone is small next to the universe, and a node-based hash map costs cache misses per lookup.
class LocalIds {
 public:
  // The id of `key` and whether it was new: a new key gets the next id.
  std::pair<uint32_t, bool> emplace(size_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& slot = slots_[position(key)];
    if (slot.key != kEmpty) return {slot.id, false};
    slot = {static_cast<uint32_t>(key), size_};
    return {size_++, true};
  }
  std::optional<uint32_t> find(size_t key) const {
    if (slots_.empty()) return std::nullopt;
    const Slot& slot = slots_[position(key)];
    if (slot.key == kEmpty) return std::nullopt;
    return slot.id;
  }

 private:
  static constexpr uint32_t kEmpty = kNone;  // universe indices are below it (UniverseGraph checks)
  struct Slot {
    uint32_t key = kEmpty, id = 0;
  };
  // Where `key` is, or the empty slot where it would go (Fibonacci hashing, linear probing).
  size_t position(size_t key) const {
    const size_t mask = slots_.size() - 1;
    size_t at = (key * 0x9E3779B97F4A7C15ull) >> shift_;
    while (slots_[at].key != kEmpty && slots_[at].key != key) at = (at + 1) & mask;
    return at;
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    shift_ = 64 - std::countr_zero(slots_.size());
    for (const Slot& slot : old)
      if (slot.key != kEmpty) slots_[position(slot.key)] = slot;
  }

  std::vector<Slot> slots_;
  int shift_ = 64;
  uint32_t size_ = 0;
};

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

// Units more than `max_depth` units below the goal are left out: breadth-first order gives each
// object its least depth, and a unit at depth d is in no tree cheaper than d times the least unit cost.
Cone backward_cone(const RetrievalProblem& problem, size_t max_depth) {
  const UniverseGraph& graph = problem.graph;
  Cone cone;
  for (size_t goal : problem.goals) cone.object(goal);
  std::vector<uint32_t> depth(cone.objects.size(), 0);  // per cone object: units between it and the goal
  for (size_t next = 0; next < cone.objects.size(); ++next) {
    const size_t object = cone.objects[next];
    if (problem.kitchen.has(object) || depth[next] >= max_depth) continue;
    const uint32_t unit_depth = depth[next] + 1;
    for (uint32_t unit : graph.producers(object)) {
      if (!cone.unit_local.emplace(unit).second) continue;
      cone.units.push_back(unit);
      cone.unit_costs.push_back(problem.costs.of(graph.universe().units[unit].motion));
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

// Knuth's valuation: a unit offers its cost plus the sum of its inputs' costs (the tree cost).
struct TreeCost {
  struct Value {
    double cost = 0;
    uint32_t via = kNone;  // the unit that makes the object; kNone for a kitchen item
  };
  const Cone& cone;
  Value combine(uint32_t unit, const std::vector<const Value*>& inputs) const {
    Value value{cone.unit_costs[unit], unit};
    for (const Value* input : inputs) value.cost += input->cost;
    return value;
  }
};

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

// Knuth's least tree cost; the tree follows the chosen producers from the goal back to the kitchen.
Found least_tree_cost(const RetrievalProblem& problem, const Cone& cone) {
  const Search<TreeCost> search = best_first(problem, cone, TreeCost{cone});
  if (!search.reached) return std::nullopt;
  std::vector<char> chosen(cone.units.size(), 0);
  std::vector<uint32_t> pending{*search.reached}, units;
  while (!pending.empty()) {
    const uint32_t unit = search.value[pending.back()]->via;
    pending.pop_back();
    if (unit == kNone || chosen[unit]) continue;
    chosen[unit] = 1;
    units.push_back(unit);
    pending.insert(pending.end(), cone.inputs.of(unit).begin(), cone.inputs.of(unit).end());
  }
  return in_firing_order(cone, *search.reached, std::move(units), search.fired_at);
}

Found least_shared_cost(const RetrievalProblem& problem, const Cone& cone, const std::vector<char>& committed) {
  const Search<SharedCost> search = best_first(problem, cone, SharedCost{cone, committed});
  if (!search.reached) return std::nullopt;
  return in_firing_order(cone, *search.reached, search.value[*search.reached]->units, search.fired_at);
}

}  // namespace

std::optional<TaskTree> OptimalRetrieval::solve(const RetrievalProblem& problem) const {
  auto tree = [&](Found& found) {
    return make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), found->first, std::move(found->second));
  };
  // The greedy tree, when there is one, bounds the cost and so the depth of the search: the cone then
  // grows with the trees, not with the universe.
  std::optional<TaskTree> greedy_tree;
  if (auto greedy = GreedyRetrieval().solve(problem))
    greedy_tree = make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), greedy->goal,
                                 needed_units(problem.graph.universe(), problem.kitchen, greedy->goal, greedy->units));
  size_t max_depth = std::numeric_limits<size_t>::max();
  if (greedy_tree && problem.costs.least() > 0)
    max_depth = static_cast<size_t>(std::floor(greedy_tree->cost / problem.costs.least() + 1e-9));
  const Cone cone = backward_cone(problem, max_depth);
  Found least = least_tree_cost(problem, cone);
  if (!least) return greedy_tree;
  TaskTree best = tree(least);
  // Sharing can make a tree of higher tree cost cheaper to execute (see the header).
  auto keep_cheaper = [&](TaskTree candidate) {
    if (candidate.cost < best.cost) best = std::move(candidate);
  };
  // Set-additive costs, then again with the units of the best tree so far free, which steers every
  // object towards the units the tree already runs; a few rounds settle it.
  std::vector<char> committed(cone.units.size(), 0);
  for (int round = 0; round < kSharingRounds; ++round) {
    Found shared = least_shared_cost(problem, cone, committed);
    if (!shared) break;
    const double before = best.cost;
    keep_cheaper(tree(shared));
    if (round > 0 && best.cost >= before) break;
    std::fill(committed.begin(), committed.end(), 0);
    for (size_t unit : best.units) committed[*cone.unit_local.find(unit)] = 1;
  }
  if (greedy_tree) keep_cheaper(std::move(*greedy_tree));
  return best;
}

}  // namespace foonkb
