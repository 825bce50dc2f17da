#include "planner/task/offline/modes.h"

#include <algorithm>
#include <functional>

#include "planner/task/offline/explanations.h"
#include "planner/task/offline/problem.h"
#include "planner/task/offline/search.h"

namespace foonkb::task::offline {
namespace {

// The states a plan passes through: `start`, then the state after each action.
std::vector<WorldState> states_along(const World& world, const WorldState& start, const std::vector<Action>& actions) {
  std::vector<WorldState> states{start};
  for (const Action& action : actions) {
    WorldState next = states.back();
    world.apply(states.back(), action, next);
    states.push_back(std::move(next));
  }
  return states;
}

// One A* through every scene from `first`; a plan it finds is the shortest below `bound`.
PlanResult joint(const Problem& problem, const WorldState& start, size_t first, size_t budget, unsigned bound) {
  PlanResult result = search(problem, start, first, problem.scenes.size(), true, {}, {budget, bound});
  if (result.status == PlanStatus::Solved) result.status = PlanStatus::ProvenShortest;
  return result;
}

// Where a search for a shorter rest of the plan `actions` (through `states`) may pay, latest first:
// before each pick that starts a hold of a thing the plan parks later, putting it down and
// picking it up again with no step using it in between (gyudon's spatula, put back between the
// Cooks so that the same hand can take the chopsticks). Step indices into `actions`.
std::vector<size_t> parked_holds(const World& world, const std::vector<WorldState>& states,
                                 const std::vector<Action>& actions) {
  auto held = [&](size_t step, EntityId thing) {
    const EntityId place = world.place(states[step], thing);
    return place != kNoEntity && world.entities()[place].kind == EntityKind::Hand;
  };
  auto uses = [&](size_t step, EntityId thing) {
    const Action& action = actions[step];
    const auto bound = action.binding.begin() + world.motions()[action.motion].variable_count;
    return std::find(action.binding.begin(), bound, thing) != bound;
  };
  std::vector<size_t> positions;
  for (EntityId thing = world.first_object(); thing < world.entities().size(); ++thing) {
    size_t picked = 0;         // the step that last put the thing into a hand
    bool down_unused = false;  // put down, and no step since has used it
    for (size_t step = 0; step < actions.size(); ++step) {
      const bool before = held(step, thing), after = held(step + 1, thing);
      if (!before && after) {
        if (down_unused) positions.push_back(picked);
        picked = step;
      } else if (before && !after) {
        down_unused = true;
        continue;
      }
      if (uses(step, thing)) down_unused = false;
    }
  }
  std::sort(positions.begin(), positions.end(), std::greater<>());
  positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
  return positions;
}

// From each of parked_holds but the start (the proof searches from there), latest first, a joint
// search through the remaining scenes for a rest shorter than the plan's (f >= its length cut),
// suffix_expansions states in all, taken off `budget` too; a rest it finds replaces the plan's,
// and the positions are found again.
void shorten_suffixes(const Problem& problem, const WorldState& start, PlanResult& result, size_t& budget) {
  size_t suffix_budget = std::min(budget, problem.settings.suffix_expansions);
  std::vector<size_t> tried;  // positions searched from since the steps before them last changed
  while (suffix_budget > 0) {
    const std::vector<WorldState> states = states_along(problem.world, start, result.actions);
    const std::vector<size_t> positions = parked_holds(problem.world, states, result.actions);
    const auto untried = std::find_if(positions.begin(), positions.end(), [&](size_t position) {
      return position > 0 && std::find(tried.begin(), tried.end(), position) == tried.end();
    });
    if (untried == positions.end()) return;
    const size_t position = *untried;
    tried.push_back(position);
    size_t scene = 0;
    while (scene < problem.scenes.size() &&
           static_cast<int>(problem.scenes[scene].index + 1) != result.plan.steps[position].scene)
      ++scene;
    if (scene == problem.scenes.size()) continue;  // a step of no searched scene: nothing to search from there
    const PlanResult rest = search(problem, states[position], scene, problem.scenes.size(), true, {},
                                   {suffix_budget, static_cast<unsigned>(result.actions.size() - position)});
    suffix_budget -= std::min(suffix_budget, rest.expansions);
    budget -= std::min(budget, rest.expansions);
    result.expansions += rest.expansions;
    result.generated += rest.generated;
    if (!rest.solved()) continue;
    result.plan.steps.resize(position);
    result.actions.resize(position);
    result.plan.steps.insert(result.plan.steps.end(), rest.plan.steps.begin(), rest.plan.steps.end());
    result.actions.insert(result.actions.end(), rest.actions.begin(), rest.actions.end());
    // The steps after `position` changed, and with them the states a later search would start from.
    std::erase_if(tried, [&](size_t earlier) { return earlier > position; });
  }
}

// While the proof leaves the plan unproven: weighted joint searches (least g + improve_weight * h
// first, which follows the heuristic deep where plain A* widens its f layers) for a plan with fewer
// steps, states with g + h at or over the plan's length cut, improve_expansions states in all, taken
// off `budget` too. A plan found replaces the plan and bounds the next search. A search that runs out
// of states below the bound proves the plan shortest, as the proof would have.
void improve(const Problem& problem, const WorldState& start, size_t first, PlanResult& result, size_t& budget) {
  size_t improve_budget = std::min(budget, problem.settings.improve_expansions);
  while (improve_budget > 0) {
    const PlanResult shorter =
        search(problem, start, first, problem.scenes.size(), true, {},
               {improve_budget, static_cast<unsigned>(result.actions.size()), problem.settings.improve_weight});
    improve_budget -= std::min(improve_budget, shorter.expansions);
    budget -= std::min(budget, shorter.expansions);
    result.expansions += shorter.expansions;
    result.generated += shorter.generated;
    if (shorter.status == PlanStatus::NoPlan) {
      result.status = PlanStatus::ProvenShortest;
      result.fewest_possible = result.actions.size();
      return;
    }
    if (!shorter.solved()) return;
    result.plan.steps = shorter.plan.steps;
    result.actions = shorter.actions;
  }
}

// Scenes from `scene` on, one search each. `budget`: expansions left for the whole plan() call,
// shared by every search it runs. after_end_state: `start` is one of the previous scene's end
// states, which may be exchanged; a search from one gets budget / (max_backtracks + 1) /
// share_divisor expansions at most.
PlanResult scene_by_scene(const Problem& problem, const WorldState& start, size_t scene, bool lookahead, size_t& budget,
                          bool after_end_state, size_t share_divisor) {
  const PlannerSettings& settings = problem.settings;
  PlanResult total;
  total.plan.recipe = problem.targets.recipe;
  if (scene == problem.scenes.size()) {
    total.status = PlanStatus::Solved;
    return total;
  }
  if (explain_unreachable(problem, start, scene, total)) return total;
  std::vector<WorldState> excluded;
  PlanResult failure;
  bool gave_up = true;  // tried every end state allowed, and the scenes after failed from each
  for (size_t attempt = 0; attempt <= (lookahead ? settings.max_backtracks : 0); ++attempt) {
    // A scene after an end state the previous scene can exchange gets a share of the budget only:
    // proving it unreachable from a bad end state (the cut onion poured in with the seasoning)
    // can take millions of states, which the previous scene's next end states need more.
    const size_t allowed = lookahead && after_end_state ? budget / (settings.max_backtracks + 1) / share_divisor : budget;
    PlanResult part = search(problem, start, scene, scene + 1, lookahead, excluded, {allowed, kUnreachable});
    budget -= std::min(budget, part.expansions);
    total.expansions += part.expansions;
    total.generated += part.generated;
    if (!part.solved()) {
      // Keep the deeper failure of a later scene unless this scene itself cannot be reached.
      if (failure.failed_scene == 0 || part.status == PlanStatus::LimitReached) failure = std::move(part);
      gave_up = false;
      break;
    }
    WorldState end = states_along(problem.world, start, part.actions).back();
    PlanResult rest = scene_by_scene(problem, end, scene + 1, lookahead, budget, true, share_divisor);
    total.expansions += rest.expansions;
    total.generated += rest.generated;
    if (rest.solved() || !lookahead) {
      rest.plan.steps.insert(rest.plan.steps.begin(), part.plan.steps.begin(), part.plan.steps.end());
      rest.actions.insert(rest.actions.begin(), part.actions.begin(), part.actions.end());
      rest.expansions = total.expansions;
      rest.generated = total.generated;
      rest.plan.recipe = problem.targets.recipe;
      return rest;
    }
    if (failure.failed_scene == 0 || rest.failed_scene > failure.failed_scene || rest.status == PlanStatus::LimitReached)
      failure = std::move(rest);
    if (failure.status == PlanStatus::LimitReached && budget == 0) {
      gave_up = false;
      break;
    }
    excluded.push_back(std::move(end));
  }
  if (gave_up && lookahead) {
    failure.status = PlanStatus::LimitReached;
    failure.reason += "; gave up after " + std::to_string(settings.max_backtracks + 1) + " end states of " +
                      scene_name(problem, scene) + ", so no plan is not proven";
  }
  failure.expansions = total.expansions;
  failure.generated = total.generated;
  return failure;
}

}  // namespace

PlanResult plan_in_mode(const Problem& problem, const WorldState& start, size_t first_scene) {
  using Mode = PlannerSettings::Mode;
  const PlannerSettings& settings = problem.settings;
  size_t first = 0;
  while (first < problem.scenes.size() && problem.scenes[first].index < first_scene) ++first;
  PlanResult unreachable;
  unreachable.plan.recipe = problem.targets.recipe;
  if (explain_unreachable(problem, start, first, unreachable)) return unreachable;
  if (settings.mode == Mode::Joint) return joint(problem, start, first, settings.max_expansions, kUnreachable);
  const bool lookahead = settings.mode != Mode::Greedy;
  size_t budget = settings.max_expansions, spent = 0;
  // Later scenes first get a small share of the budget, then the full share: most are reached with
  // little search, and proving one unreachable from a bad end state costs the most.
  PlanResult result;
  for (size_t divisor : {size_t{16}, size_t{1}}) {
    result = scene_by_scene(problem, start, first, lookahead, budget, false, divisor);
    spent += result.expansions;
    if (result.solved() || !lookahead || budget == 0) break;
  }
  result.expansions = spent;
  result.fewest_possible = 0;  // the scene searches' bounds are for one scene each
  if (settings.mode != Mode::Shortest) return result;
  if (!result.solved()) {
    // Lookahead gave up (its backtracks or its shares of the budget ran out), so a plan may still
    // exist: the joint search decides with what is left.
    if (result.status != PlanStatus::LimitReached || budget == 0) return result;
    PlanResult decided = joint(problem, start, first, budget, kUnreachable);
    decided.expansions += spent;
    decided.generated += result.generated;
    return decided;
  }
  shorten_suffixes(problem, start, result, budget);
  // The plan is an upper bound: a joint search for a plan with fewer steps that runs out of states
  // without finding one proves it shortest.
  PlanResult shorter = joint(problem, start, first, std::min(budget, settings.proof_expansions),
                             static_cast<unsigned>(result.plan.steps.size()));
  budget -= std::min(budget, shorter.expansions);
  shorter.expansions += result.expansions;
  shorter.generated += result.generated;
  if (shorter.solved()) return shorter;
  if (shorter.status != PlanStatus::LimitReached) result.status = PlanStatus::ProvenShortest;
  result.fewest_possible = shorter.fewest_possible;
  result.expansions = shorter.expansions;
  result.generated = shorter.generated;
  if (result.status != PlanStatus::ProvenShortest) improve(problem, start, first, result, budget);
  return result;
}

}  // namespace foonkb::task::offline
