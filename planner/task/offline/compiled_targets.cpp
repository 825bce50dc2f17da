#include "planner/task/offline/compiled_targets.h"

#include <algorithm>
#include <utility>

#include "planner/task/offline/explanations.h"
#include "planner/task/offline/successors.h"
#include "src/model/error.h"

namespace foonkb::task::offline {

std::vector<Check> scene_checks(const World& world, const Targets& targets, size_t s) {
  auto fail = [&](const std::string& path, const std::string& message) {
    throw Error(ErrorKind::BadInput, message, Location{targets.file, 0, path});
  };
  const std::string& kitchen = world.environment().file;
  const TargetScene& scene = targets.scenes[s];
  std::vector<Check> checks;
  for (size_t t = 0; t < scene.targets.size(); ++t) {
    const TargetState& target = scene.targets[t];
    const std::string base = "/scenes/" + std::to_string(s) + "/targets/" + std::to_string(t);
    auto entity = world.find(target.object);
    if (!entity) fail(base + "/object", "'" + target.object + "' is not in the kitchen " + kitchen + world.suggestion(target.object));
    const Entity& thing = world.entities()[*entity];
    const bool is_hand = thing.kind == EntityKind::Hand;
    if (thing.kind == EntityKind::Region) fail(base + "/object", target.object + " is a region; it has no state");
    for (const auto& [attribute, value] : target.attributes) {
      const std::string path = base + "/" + (attribute == "place" || attribute == "holding" || attribute == "status"
                                                 ? attribute
                                                 : "attributes/" + attribute);
      Check check{*entity, AttributeCode::Declared, 0, 0, {}, thing.name + " " + attribute + " " + value};
      if (attribute == "holding" || attribute == "place") {
        if ((attribute == "holding") != is_hand)
          fail(path, is_hand ? "a hand has no place; use holding" : target.object + " is not a hand; use place");
        check.attribute = attribute == "holding" ? AttributeCode::Holding : AttributeCode::Place;
        if (attribute == "holding" && value == "empty") {
          check.value = kNoEntity;
        } else {
          auto id = world.find(value);
          if (!id) fail(path, "'" + value + "' is not in the kitchen " + kitchen + world.suggestion(value));
          check.value = *id;
        }
      } else {
        if (is_hand) fail(path, "a hand has no " + attribute);
        for (size_t a = 0; a < world.library().attributes().size(); ++a) {
          const AttributeSpec& spec = world.library().attributes()[a];
          if (spec.name != attribute) continue;
          check.declared = static_cast<uint8_t>(a);
          check.value = static_cast<EntityId>(std::find(spec.values.begin(), spec.values.end(), value) - spec.values.begin());
        }
      }
      checks.push_back(std::move(check));
    }
    if (target.contents) {
      if (thing.kind != EntityKind::Container && thing.kind != EntityKind::Machine)
        fail(base + "/contents", target.object + " is " + std::string(kind_name(thing.kind)) + "; it has no contents");
      Check check{*entity, AttributeCode::Contents, 0, 0, {}, ""};
      std::vector<std::string> names;
      for (size_t m = 0; m < target.contents->size(); ++m) {
        auto id = world.find((*target.contents)[m]);
        if (!id || !world.is_object(*id))
          fail(base + "/contents/" + std::to_string(m), "'" + (*target.contents)[m] + "' is not an object of the kitchen " +
                                                           kitchen + world.suggestion((*target.contents)[m]));
        check.members.push_back(*id);
        names.push_back(world.name(*id));
      }
      std::sort(check.members.begin(), check.members.end());
      check.text = thing.name + " contents {" + join(names, ", ") + "}";
      checks.push_back(std::move(check));
    }
  }
  return checks;
}

namespace {

// The goal nodes of an object's graph where all of `checks` on it hold.
std::vector<bool> goal_nodes(const World& world, const Relaxation& relaxation, size_t object,
                             const std::vector<const Check*>& checks) {
  const EntityId self = static_cast<EntityId>(world.first_object() + object);
  std::vector<bool> goal(relaxation.node_count(), false);
  for (size_t node = 0; node < goal.size(); ++node) {
    const EntityId place = relaxation.place_at(node);
    bool holds = place != self;
    for (const Check* check : checks) {
      if (check->attribute == AttributeCode::Contents) holds = holds && place == check->entity;
      else if (check->attribute == AttributeCode::Place) holds = holds && place == check->value;
      else holds = holds && relaxation.value_at(node, check->declared) == check->value;
    }
    goal[node] = holds;
  }
  return goal;
}

// Per-object goals for the heuristic: its own place and attribute checks, and being inside a
// container whose contents are targeted.
std::vector<ObjectGoal> scene_goals(const World& world, Relaxation& relaxation, const std::vector<Check>& checks) {
  std::vector<std::pair<size_t, std::vector<const Check*>>> by_object;
  auto add_goal = [&](EntityId entity, const Check* check) {
    const size_t object = entity - world.first_object();
    auto found = std::find_if(by_object.begin(), by_object.end(), [&](const auto& item) { return item.first == object; });
    if (found == by_object.end()) found = by_object.insert(by_object.end(), {object, {}});
    found->second.push_back(check);
  };
  for (const Check& check : checks) {
    if (check.attribute == AttributeCode::Place || check.attribute == AttributeCode::Declared) add_goal(check.entity, &check);
    if (check.attribute == AttributeCode::Contents)
      for (EntityId member : check.members) add_goal(member, &check);
  }
  std::vector<bool> goal_objects(world.entities().size(), false);
  for (const auto& item : by_object) goal_objects[world.first_object() + item.first] = true;
  std::vector<ObjectGoal> goals;
  for (auto& [object, object_checks] : by_object) {
    relaxation.build_projection(object);
    std::vector<bool> goal = goal_nodes(world, relaxation, object, object_checks);
    std::vector<bool> may_end_in(world.entities().size(), false);
    for (size_t node = 0; node < goal.size(); ++node)
      if (goal[node]) may_end_in[relaxation.place_at(node)] = true;
    goals.push_back(relaxation.costs_to(object, std::move(goal), std::move(may_end_in), nullptr, goal_objects));
  }
  return goals;
}

// Chains: an object's distance through its targets of scene s and then of every later scene, in
// order (each later target must hold at its own scene's end), built from the last scene back to s.
// Each chain is built anew with the goal objects of all the scenes it spans: the pours out of a
// container and its picks are counted apart from the container's own way only when the container
// is no goal object of the chain, since its own way may already hold those picks (the meat tray
// picked to go to the Workspace pours the beef out on the way).
void link_chains(const World& world, const Relaxation& relaxation, std::vector<CompiledScene>& scenes) {
  for (size_t s = 0; s < scenes.size(); ++s) {
    std::vector<bool> chain_objects(world.entities().size(), false);
    for (size_t later = s; later < scenes.size(); ++later)
      for (const ObjectGoal& goal : scenes[later].goals) chain_objects[world.first_object() + goal.object] = true;
    std::vector<ObjectGoal> chain;
    for (size_t from = scenes.size(); from-- > s;)
      for (const ObjectGoal& goal : scenes[from].goals) {
        auto later = std::find_if(chain.begin(), chain.end(), [&](const ObjectGoal& item) { return item.object == goal.object; });
        ObjectGoal linked = relaxation.costs_to(goal.object, goal.goal, goal.may_end_in,
                                                later != chain.end() ? &*later : nullptr, chain_objects);
        if (later != chain.end()) *later = std::move(linked);
        else chain.push_back(std::move(linked));
      }
    scenes[s].chain = std::move(chain);
  }
}

void link_previous_targets(std::vector<CompiledScene>& scenes) {
  for (size_t s = 0; s < scenes.size(); ++s)
    for (Check& check : scenes[s].checks)
      for (size_t p = s; check.attribute == AttributeCode::Declared && check.previous_scene == kNoScene && p-- > 0;)
        for (const Check& earlier : scenes[p].checks)
          if (earlier.attribute == AttributeCode::Declared && earlier.entity == check.entity && earlier.declared == check.declared) {
            check.previous_scene = p;
            check.previous_value = earlier.value;
          }
}

// A container whose last target (scene k) puts it down (the pan on the stove, scene 2) and out of
// which an object must be poured after a scene j >= k (the seasoning, in the pan at scene 7, goes
// to the rice bowl). Admissible: for a state before scene k, the picks the container's own way
// counts happen by scene k's end; at that end it is in no hand, and the pour after scene j's end
// needs it in one, so there is one more pick after. The object's state at scene j's end is one
// its scene-j targets allow and one reachable in its relaxed graph (a superset of its real ways)
// from where it is now; every relaxed way from there on to its later targets pours it out.
void mark_repicks(const World& world, const Relaxation& relaxation, const LibraryPremises& premises,
                  std::vector<CompiledScene>& scenes) {
  std::vector<size_t> last_put_down(world.entities().size(), scenes.size());  // scene, or none
  for (EntityId container : relaxation.pour_containers())
    for (size_t s = 0; s < scenes.size(); ++s)
      for (const Check& check : scenes[s].checks)
        if (check.entity == container)
          last_put_down[container] =
              check.attribute == AttributeCode::Place && world.entities()[check.value].kind != EntityKind::Hand ? s
                                                                                                               : scenes.size();
  std::vector<std::vector<std::vector<bool>>> reachability(world.object_count());  // per object, when needed
  auto reached_from = [&](size_t object) -> const std::vector<std::vector<bool>>& {
    auto& reached = reachability[object];
    if (reached.empty()) reached = relaxation.reachability(object);
    return reached;
  };
  auto goal_of = [](const std::vector<ObjectGoal>& goals, size_t object) {
    return std::find_if(goals.begin(), goals.end(), [&](const ObjectGoal& item) { return item.object == object; });
  };
  for (size_t s = 0; s < scenes.size(); ++s)
    for (ObjectGoal& chained : scenes[s].chain) {
      const size_t nodes = relaxation.node_count();
      chained.repick_bits.assign(nodes, 0);
      for (EntityId container : relaxation.pour_containers()) {
        // A container of a tool's use: its pick may be the one counted for a missing tool.
        const size_t put_down = last_put_down[container];
        if (put_down < s || put_down >= scenes.size() || premises.is_tool_use(world.entities()[container].use)) continue;
        const uint32_t bit = relaxation.pour_container_bit(container);
        for (size_t j = put_down; j + 1 < scenes.size(); ++j) {
          auto here = goal_of(scenes[j].goals, chained.object);
          auto after = goal_of(scenes[j + 1].chain, chained.object);
          if (here == scenes[j].goals.end() || after == scenes[j + 1].chain.end()) continue;
          std::vector<size_t> targets_held;
          for (size_t node = 0; node < here->goal.size(); ++node)
            if (here->goal[node] && after->distance[node] != kFar) targets_held.push_back(node);
          const auto& reached = reached_from(chained.object);
          for (size_t start = 0; start < nodes; ++start)
            if (std::all_of(targets_held.begin(), targets_held.end(), [&](size_t node) {
                  return !reached[start][node] || (after->forced_pours[node] & bit) != 0;
                }))
              chained.repick_bits[start] |= bit;
        }
      }
    }
}

}  // namespace

std::vector<CompiledScene> compile_targets(const World& world, const Targets& targets, Relaxation& relaxation,
                                           const LibraryPremises& premises) {
  std::vector<CompiledScene> scenes;
  for (size_t s = 0; s < targets.scenes.size(); ++s) {
    const TargetScene& scene = targets.scenes[s];
    if (!scene.relevant || scene.targets.empty()) continue;
    CompiledScene compiled{s, scene_checks(world, targets, s), {}, {}};
    compiled.goals = scene_goals(world, relaxation, compiled.checks);
    scenes.push_back(std::move(compiled));
  }
  link_chains(world, relaxation, scenes);
  link_previous_targets(scenes);
  mark_repicks(world, relaxation, premises, scenes);
  return scenes;
}

std::vector<bool> projected_attributes(const World& world, const Targets& targets, const LibraryPremises& premises) {
  const size_t attribute_count = world.library().attributes().size();
  std::vector<bool> projected(attribute_count, false), wanted(attribute_count * 256, false);
  for (size_t s = 0; s < targets.scenes.size(); ++s) {
    if (!targets.scenes[s].relevant) continue;
    for (const Check& check : scene_checks(world, targets, s))
      if (check.attribute == AttributeCode::Declared) {
        projected[check.declared] = true;
        wanted[check.declared * 256 + check.value] = true;
      }
  }
  const std::vector<bool> needed = needed_motions(world, premises.applies, std::move(wanted));
  for (size_t m = 0; m < needed.size(); ++m)
    if (needed[m])
      for (const CompiledCondition& condition : world.motions()[m].conditions)
        if (condition.attribute == AttributeCode::Declared) projected[condition.declared] = true;
  return projected;
}

bool holds(const World& world, const WorldState& state, const Check& check) {
  switch (check.attribute) {
    case AttributeCode::Place: return world.place(state, check.entity) == check.value;
    case AttributeCode::Holding: return world.holding(state, check.entity) == check.value;
    case AttributeCode::Declared: return world.value(state, check.entity, check.declared) == check.value;
    case AttributeCode::Contents: {
      size_t member = 0;
      for (size_t o = 0, n = world.object_count(); o < n; ++o) {
        if (state.values[o * world.stride()] != check.entity) continue;
        const EntityId id = static_cast<EntityId>(world.first_object() + o);
        if (member >= check.members.size() || check.members[member] != id) return false;
        ++member;
      }
      return member == check.members.size();
    }
    default: return false;
  }
}

bool all_hold(const World& world, const WorldState& state, const CompiledScene& scene) {
  return std::all_of(scene.checks.begin(), scene.checks.end(), [&](const Check& check) { return holds(world, state, check); });
}

}  // namespace foonkb::task::offline
