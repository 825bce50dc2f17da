#include "planner/task/offline/search.h"

#include <algorithm>

#include "planner/task/offline/explanations.h"
#include "planner/task/offline/open_list.h"
#include "planner/task/offline/problem.h"
#include "planner/task/offline/state_registry.h"
#include "planner/task/validator.h"

namespace foonkb::task::offline {
namespace {

// The plan that leads to `goal`, steps carrying the 1-based targets scene they were taken in.
void trace_plan(const Problem& problem, const StateRegistry& registry, uint32_t goal, PlanResult& result) {
  std::vector<uint32_t> path;
  for (uint32_t at = goal; registry.node(at).parent != StateRegistry::kNoParent; at = registry.node(at).parent)
    path.push_back(at);
  std::reverse(path.begin(), path.end());
  Validator validator(problem.world);
  for (uint32_t at : path) {
    const StateRegistry::Node& node = registry.node(at);
    PlanStep step = validator.to_step(node.action);
    step.scene = static_cast<int>(problem.scenes[registry.node(node.parent).scene].index + 1);
    result.plan.steps.push_back(std::move(step));
    result.actions.push_back(node.action);
  }
}

}  // namespace

PlanResult search(const Problem& problem, const WorldState& start, size_t first, size_t last, bool prune_dead_ends,
                  const std::vector<WorldState>& excluded, SearchLimits limits) {
  const World& world = problem.world;
  PlanResult result;
  result.status = PlanStatus::NoPlan;
  result.plan.recipe = problem.targets.recipe;
  auto advance = [&](const WorldState& state, size_t scene) {
    while (scene < last && all_hold(world, state, problem.scenes[scene])) ++scene;
    return scene;
  };
  const size_t width = start.values.size();
  StateRegistry registry(width);
  OpenList open;

  auto add = [&](const WorldState& state, uint32_t scene, uint32_t parent, uint16_t g, const Action& action) {
    uint32_t& entry = registry.slot(state.values.data(), scene);
    if (entry && registry.node(entry - 1).g <= g) return;
    const unsigned h = problem.heuristic(problem, state, scene, last);
    if (h == kUnreachable || g + h > problem.settings.max_depth) return;
    if (g + h >= limits.bound) return;
    if (prune_dead_ends && scene < problem.scenes.size() && last != problem.scenes.size() &&
        problem.heuristic(problem, state, scene, problem.scenes.size()) == kUnreachable)
      return;
    const unsigned future = prune_dead_ends ? future_cost(problem, state, scene) : 0;
    if (entry) {
      // Found a shorter way: the heuristic is admissible but not always consistent, so a closed
      // state is opened again and the first plan taken from the open list stays the shortest.
      StateRegistry::Node& known = registry.node(entry - 1);
      known.closed = false;
      known.g = g;
      known.parent = parent;
      known.action = action;
      open.push(g + limits.weight * h, h, future, entry - 1);
      return;
    }
    const uint32_t id = registry.add(entry, state.values.data(), {parent, g, static_cast<uint16_t>(scene), false, action});
    open.push(g + limits.weight * h, h, future, id);
    ++result.generated;
  };

  const Relevance relevance = relevant_things(problem, start, first);
  add(start, static_cast<uint32_t>(advance(start, first)), StateRegistry::kNoParent, 0, Action{});
  uint32_t best = 0;  // the node that got furthest (scenes, then closest by heuristic)
  unsigned best_h = kUnreachable;
  WorldState current, next;
  current.values.resize(width);
  std::vector<Action> actions;
  while (!open.empty()) {
    const OpenList::Entry top = open.pop();
    StateRegistry::Node& node = registry.node(top.node);
    if (node.closed || top.f != node.g + limits.weight * top.h) continue;
    node.closed = true;
    // Every plan passes through an open state whose f is at most its length: none is shorter than the least f open.
    if (limits.weight == 1) result.fewest_possible = std::max<size_t>(result.fewest_possible, top.f);
    if (node.scene > registry.node(best).scene || (node.scene == registry.node(best).scene && top.h < best_h)) {
      best = top.node;
      best_h = top.h;
    }
    if (node.scene == last && std::none_of(excluded.begin(), excluded.end(), [&](const WorldState& state) {
          return std::equal(state.values.begin(), state.values.end(), registry.values(top.node));
        })) {
      trace_plan(problem, registry, top.node, result);
      result.status = PlanStatus::Solved;
      return result;
    }
    if (result.expansions++ >= limits.budget) {
      result.status = PlanStatus::LimitReached;
      break;
    }
    std::copy(registry.values(top.node), registry.values(top.node) + width, current.values.begin());
    const uint32_t parent = top.node;
    const uint16_t g = static_cast<uint16_t>(node.g + 1);
    const uint32_t scene = node.scene;
    problem.successors.generate(current, relevance, actions);
    for (const Action& action : actions) {
      next.values = current.values;
      world.apply(current, action, next);
      add(next, static_cast<uint32_t>(advance(next, scene)), parent, g, action);
    }
  }
  const bool limit_reached = result.status == PlanStatus::LimitReached;
  if (!limit_reached && limits.bound != kUnreachable) result.fewest_possible = limits.bound;
  const size_t stuck = std::min<size_t>(registry.empty() ? first : registry.node(best).scene, last - 1);
  result.failed_scene = static_cast<int>(problem.scenes[stuck].index + 1);
  WorldState closest;
  if (!registry.empty()) closest.values.assign(registry.values(best), registry.values(best) + width);
  result.reason = explain_stuck(problem, stuck, registry.empty() ? nullptr : &closest, limit_reached, result.expansions);
  return result;
}

}  // namespace foonkb::task::offline
