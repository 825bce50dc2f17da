// Both passes settle objects in order of least value as in Dijkstra; a unit fires once its last
// input settles and offers (its cost + the inputs combined) to each output. Sum and max with
// non-negative costs are superior functions, so an object's value is final when it settles. Ties go
// to the unit that fired first, and equal values settle in ascending object index: deterministic.
#include "src/graph/least_costs.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

namespace foonkb {
namespace {

struct Pass {
  std::vector<double> value;                // per object
  std::vector<uint32_t> producer, fired_at;  // per object, per unit
  std::vector<double> offered;              // per unit: what it offered its outputs (infinite if it never fired)
};

template <class Combine>
Pass settle_forward(const UniverseGraph& graph, const AvailableObjects& kitchen, const std::vector<double>& unit_cost,
                    Combine combine) {
  const size_t object_count = graph.object_count(), unit_count = graph.unit_count();
  Pass pass{std::vector<double>(object_count, std::numeric_limits<double>::infinity()),
            std::vector<uint32_t>(object_count, LeastCosts::kNoUnit),
            std::vector<uint32_t>(unit_count, LeastCosts::kNoUnit),
            std::vector<double>(unit_count, std::numeric_limits<double>::infinity())};
  std::vector<char> settled(object_count, 0);
  std::vector<uint32_t> waiting(unit_count);
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  uint32_t fired = 0;

  auto fire = [&](size_t unit) {
    pass.fired_at[unit] = fired++;
    double inputs = 0;
    for (uint32_t input : graph.inputs(unit)) inputs = combine(inputs, pass.value[input]);
    const double value = unit_cost[unit] + inputs;
    pass.offered[unit] = value;
    for (uint32_t output : graph.outputs(unit)) {
      if (settled[output] || value >= pass.value[output]) continue;
      pass.value[output] = value;
      pass.producer[output] = static_cast<uint32_t>(unit);
      frontier.emplace(value, output);
    }
  };
  for (size_t object : kitchen.objects()) {
    pass.value[object] = 0;
    frontier.emplace(0, static_cast<uint32_t>(object));
  }
  for (size_t unit = 0; unit < unit_count; ++unit) {
    waiting[unit] = static_cast<uint32_t>(graph.inputs(unit).size());
    if (waiting[unit] == 0) fire(unit);
  }
  while (!frontier.empty()) {
    const auto [value, object] = frontier.top();
    frontier.pop();
    if (settled[object] || value > pass.value[object]) continue;
    settled[object] = 1;
    graph.for_each_consumer(object, [&](size_t unit) {
      if (--waiting[unit] == 0) fire(unit);
    });
  }
  return pass;
}

}  // namespace

LeastCosts::LeastCosts(const UniverseGraph& graph, const AvailableObjects& kitchen, const UnitCosts& costs) {
  const Universe& universe = graph.universe();
  unit_cost_.reserve(universe.units.size());
  for (const UniverseUnit& unit : universe.units) unit_cost_.push_back(costs.of(unit.motion));
  Pass tree = settle_forward(graph, kitchen, unit_cost_, std::plus<double>());
  tree_cost_ = std::move(tree.value);
  producer_ = std::move(tree.producer);
  fired_at_ = std::move(tree.fired_at);
  unit_tree_cost_ = std::move(tree.offered);
  Pass bound = settle_forward(graph, kitchen, unit_cost_, [](double a, double b) { return std::max(a, b); });
  lower_bound_ = std::move(bound.value);
  unit_lower_bound_ = std::move(bound.offered);

  std::vector<uint32_t> ways;
  for (size_t object = 0; object < graph.object_count(); ++object) {
    ways.clear();
    for (uint32_t unit : graph.producers(object))
      if (fired_at_[unit] != kNoUnit) ways.push_back(unit);
    // Producers come in ascending index, so a stable sort keeps that order among equal costs.
    std::stable_sort(ways.begin(), ways.end(),
                     [&](uint32_t a, uint32_t b) { return unit_tree_cost_[a] < unit_tree_cost_[b]; });
    ways_.items.insert(ways_.items.end(), ways.begin(), ways.end());
    ways_.close_list();
  }
}

}  // namespace foonkb
