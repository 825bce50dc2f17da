#include "planner/task/offline/heuristics.h"

#include <algorithm>
#include <bit>

#include "planner/task/offline/problem.h"

namespace foonkb::task::offline {
namespace {

size_t missing_use(const Estimate& estimate, uint16_t use) {
  return static_cast<size_t>(
      std::count(estimate.missing_uses.begin(), estimate.missing_uses.begin() + estimate.missing, use));
}

bool is_goal_object(const Estimate& estimate, EntityId entity) {
  const EntityId first_object = estimate.problem.world.first_object();
  return std::any_of(estimate.goals.begin(), estimate.goals.end(),
                     [&](const ObjectGoal& goal) { return goal.object + first_object == entity; });
}

EntityId object_of(const Estimate& estimate, const ObjectGoal& goal) {
  return static_cast<EntityId>(estimate.problem.world.first_object() + goal.object);
}

// Does some hand hold nothing, or a thing `may_hold` accepts?
template <typename Accept>
bool some_hand_empty_or(const Estimate& estimate, Accept&& may_hold) {
  const World& world = estimate.problem.world;
  return std::any_of(estimate.problem.hands.begin(), estimate.problem.hands.end(), [&](EntityId hand) {
    const EntityId object = world.holding(estimate.state, hand);
    return object == kNoEntity || may_hold(object);
  });
}

// Sealed in a container no hand holds, and wanted elsewhere: that container must be picked up
// (the seasoning leaves its cup only by a Pour from a hand), which moves the object not at all.
bool sealed_in_unheld_container(const Estimate& estimate, const ObjectGoal& goal, size_t node) {
  const World& world = estimate.problem.world;
  const EntityId holder = world.place(estimate.state, object_of(estimate, goal));
  return estimate.problem.premises.contents_move_from_hand && world.is_object(holder) && !goal.may_end_in[holder] &&
         estimate.problem.relaxation.sealed_in_place(goal.object, node) &&
         world.entities()[world.place(estimate.state, holder)].kind != EntityKind::Hand &&
         missing_use(estimate, world.entities()[holder].use) == 0;
}

// Tools still to be picked up: a value only a held tool of some use can set (cut: a knife) is
// wanted and no hand holds such a tool. A thing comes into a hand only by a motion that moves
// nothing else, so these picks are actions no object's own distance counts.
void find_missing_tools(Estimate& estimate) {
  const Problem& problem = estimate.problem;
  const World& world = problem.world;
  for (size_t s = estimate.first; s < estimate.last; ++s)
    for (const Check& check : problem.scenes[s].checks) {
      if (check.attribute != AttributeCode::Declared) continue;
      const uint16_t use = problem.premises.tool_use_for_value[check.declared][check.value];
      if (use == 0 || world.value(estimate.state, check.entity, check.declared) == check.value) continue;
      if (missing_use(estimate, use) > 0) continue;
      const bool held = std::any_of(problem.hands.begin(), problem.hands.end(), [&](EntityId hand) {
        const EntityId object = world.holding(estimate.state, hand);
        return object != kNoEntity && world.entities()[object].use == use;
      });
      if (!held && estimate.missing < estimate.missing_uses.size()) estimate.missing_uses[estimate.missing++] = use;
    }
}

// Containers to pick up, one pick each whoever is in them: those sealing an object now, or those
// some object's way must be poured out of (each needs its own pick after the object went in, as
// nothing goes into a held container). A goal object whose own way still counts a pick of it is
// left out, as a forced pick of it may be that same pick (the meat tray picked to go to the
// Workspace pours the beef out on the way), unless it must be picked again (mark_repicks).
unsigned count_container_picks(const Estimate& estimate) {
  const Problem& problem = estimate.problem;
  const World& world = problem.world;
  const Relaxation& relaxation = problem.relaxation;
  const bool pour_needs_pick = problem.premises.pour_needs_pick;
  unsigned pour_picks = 0;
  uint32_t forced_picks = 0, own_picks = 0, repicks = 0;
  std::array<EntityId, 8> sealed_holders{};  // containers to be picked up, not goal objects themselves
  size_t sealed = 0;
  for (size_t g = 0; g < estimate.goals.size(); ++g) {
    const ObjectGoal& goal = estimate.goals[g];
    const size_t node = estimate.nodes[g];
    const EntityId self = object_of(estimate, goal);
    const EntityId holder = world.place(estimate.state, self);
    if (goal.picks[node] > 0) own_picks |= relaxation.pour_container_bit(self);
    if (!goal.repick_bits.empty()) repicks |= goal.repick_bits[node];
    if (pour_needs_pick) {
      // The first pour out of a container in a hand now needs no pick.
      const bool held_now = world.is_object(holder) && world.entities()[world.place(estimate.state, holder)].kind == EntityKind::Hand;
      pour_picks = std::max<unsigned>(pour_picks, goal.pour_picks[node] - (held_now && goal.pour_picks[node] > 0 ? 1 : 0));
      forced_picks |= goal.forced_pours[node] & goal.pick_bits & ~(held_now ? relaxation.pour_container_bit(holder) : 0);
    }
    if (sealed_in_unheld_container(estimate, goal, node) && !is_goal_object(estimate, holder) &&
        sealed < sealed_holders.size() &&
        std::find(sealed_holders.begin(), sealed_holders.begin() + sealed, holder) == sealed_holders.begin() + sealed)
      sealed_holders[sealed++] = holder;
  }
  forced_picks = (forced_picks & ~own_picks) | (pour_needs_pick ? repicks : 0);
  unsigned picks = std::max({static_cast<unsigned>(sealed), pour_picks, static_cast<unsigned>(std::popcount(forced_picks))});
  const EntityId first_object = world.first_object();
  for (size_t m = 0; m < estimate.missing; ++m)
    if (std::none_of(estimate.goals.begin(), estimate.goals.end(), [&](const ObjectGoal& goal) {
          return world.entities()[goal.object + first_object].use == estimate.missing_uses[m];
        }))
      ++picks;
  return picks;
}

// A pour empties one container, a stir (Mix, Cook) moves nothing: they are different actions.
unsigned count_shared_actions(const Estimate& estimate) {
  uint32_t forced_pours = 0;  // distinct containers that must be poured out: one pour each
  unsigned stirs_largest = 0, shared_largest = 0;
  for (size_t g = 0; g < estimate.goals.size(); ++g) {
    const ObjectGoal& goal = estimate.goals[g];
    const size_t node = estimate.nodes[g];
    forced_pours |= goal.forced_pours[node];
    stirs_largest = std::max<unsigned>(stirs_largest, goal.stirs[node]);
    shared_largest = std::max<unsigned>(shared_largest, goal.shared[node]);
  }
  const unsigned stirs = std::max(stirs_largest, stir_windows(estimate.problem, estimate.state, estimate.first, estimate.last));
  return std::max(shared_largest, estimate.problem.premises.one_variable_a_motion
                                      ? static_cast<unsigned>(std::popcount(forced_pours)) + stirs
                                      : stirs);
}

}  // namespace

Estimate::Estimate(const Problem& problem, const WorldState& state, size_t first, size_t last)
    : problem(problem),
      state(state),
      first(first),
      last(last),
      // The whole rest of the recipe (chain), or one scene alone.
      goals(last == problem.scenes.size() ? problem.scenes[first].chain : problem.scenes[first].goals) {
  find_missing_tools(*this);
  nodes.reserve(goals.size());
  for (const ObjectGoal& goal : goals) {
    nodes.push_back(problem.relaxation.abstract_node(state, goal.object));
    if (goal.distance[nodes.back()] == kFar) {
      dead_end = true;
      return;
    }
  }
  container_picks = count_container_picks(*this);
  shared_actions = count_shared_actions(*this);
}

unsigned single_object_bound(const Estimate& estimate) {
  const World& world = estimate.problem.world;
  unsigned largest = 0;
  for (size_t g = 0; g < estimate.goals.size(); ++g) {
    const ObjectGoal& goal = estimate.goals[g];
    const size_t node = estimate.nodes[g];
    const EntityId self = object_of(estimate, goal);
    // Picking this object up is counted by its own distance already.
    unsigned extra = static_cast<unsigned>(estimate.missing - missing_use(estimate, world.entities()[self].use));
    if (sealed_in_unheld_container(estimate, goal, node)) ++extra;
    // A pick needs an empty hand: with every hand holding something other than this object, one
    // of them must first put its thing down.
    if (extra > 0 && !some_hand_empty_or(estimate, [&](EntityId object) { return object == self; })) ++extra;
    largest = std::max<unsigned>(largest, goal.distance[node] + extra);
  }
  return largest;
}

unsigned additive_bound(const Estimate& estimate) {
  unsigned exclusive_sum = 0;
  for (size_t g = 0; g < estimate.goals.size(); ++g) exclusive_sum += estimate.goals[g].exclusive[estimate.nodes[g]];
  unsigned picks = estimate.container_picks;
  // Every hand full of things that are no goal object's: one of them is put down before a pick.
  if (picks > 0 && !some_hand_empty_or(estimate, [&](EntityId object) { return is_goal_object(estimate, object); }))
    ++picks;
  return exclusive_sum + picks + estimate.shared_actions;
}

unsigned hands_bound(const Estimate& estimate) {
  const World& world = estimate.problem.world;
  unsigned pick_sum = 0, change_sum = 0;
  for (size_t g = 0; g < estimate.goals.size(); ++g) {
    pick_sum += estimate.goals[g].picks[estimate.nodes[g]];
    change_sum += estimate.goals[g].changes[estimate.nodes[g]];
  }
  const unsigned all_picks = pick_sum + estimate.container_picks;
  const auto& hands = estimate.problem.hands;
  const auto empty = static_cast<unsigned>(
      std::count_if(hands.begin(), hands.end(), [&](EntityId hand) { return world.holding(estimate.state, hand) == kNoEntity; }));
  return all_picks + (all_picks > empty ? all_picks - empty : 0) + change_sum + estimate.shared_actions;
}

unsigned stir_windows(const Problem& problem, const WorldState& state, size_t first, size_t last) {
  struct Window {
    size_t value, start, end;  // value: attribute * 256 + value; scenes start..end
  };
  // Leaving windows out keeps the count a lower bound.
  std::array<Window, 32> windows;
  size_t count = 0;
  for (size_t s = first; s < last; ++s)
    for (const Check& check : problem.scenes[s].checks) {
      if (check.attribute != AttributeCode::Declared || !problem.premises.stir_value[check.declared][check.value]) continue;
      // The value at the previous target on this attribute, or now when that scene is done.
      const bool from_now = check.previous_scene == kNoScene || check.previous_scene < first;
      const size_t start = from_now ? first : check.previous_scene + 1;
      const EntityId before = from_now ? problem.world.value(state, check.entity, check.declared) : check.previous_value;
      if (before != check.value && count < windows.size())
        windows[count++] = Window{check.declared * size_t{256} + check.value, start, s};
    }
  // Per value, by earliest end: a stir at the end of the first window not yet served lies in every
  // window that starts by then, and the next window that starts later needs one more.
  std::sort(windows.begin(), windows.begin() + count, [](const Window& a, const Window& b) {
    return a.value != b.value ? a.value < b.value : a.end < b.end;
  });
  unsigned stirs = 0;
  for (size_t w = 0, served = 0; w < count; ++w)
    if (w == 0 || windows[w].value != windows[w - 1].value || windows[w].start > served) {
      ++stirs;
      served = windows[w].end;
    }
  return stirs;
}

unsigned future_cost(const Problem& problem, const WorldState& state, size_t scene) {
  if (scene >= problem.scenes.size()) return 0;
  unsigned sum = 0;
  for (const ObjectGoal& goal : problem.scenes[scene].chain)
    sum += goal.distance[problem.relaxation.abstract_node(state, goal.object)];
  return sum;
}

MaxEvaluator::MaxEvaluator(const LibraryPremises& premises) : bounds_{&single_object_bound, &additive_bound} {
  if (premises.one_thing_a_hand) bounds_.push_back(&hands_bound);
}

unsigned MaxEvaluator::operator()(const Problem& problem, const WorldState& state, size_t first, size_t last) const {
  if (first >= last) return 0;
  const Estimate estimate(problem, state, first, last);
  if (estimate.dead_end) return kUnreachable;
  unsigned largest = 0;
  for (Bound bound : bounds_) largest = std::max(largest, bound(estimate));
  return largest;
}

}  // namespace foonkb::task::offline
