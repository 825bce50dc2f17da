#include "planner/task/offline_planner.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <functional>
#include <limits>
#include <queue>

#include "src/model/error.h"
#include "planner/task/validator.h"
#include "src/model/identity.h"

namespace foonkb::task {
namespace {

constexpr unsigned kUnreachable = std::numeric_limits<unsigned>::max();
constexpr uint8_t kFar = 255;

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : std::string(separator)) + item;
  return text;
}

// The open-addressing table of search nodes: the node index + 1 per slot, 0 = empty.
uint64_t hash_values(const uint16_t* values, size_t count, uint32_t scene) {
  uint64_t hash = 1469598103934665603ull ^ scene;
  for (size_t i = 0; i < count; ++i) {
    hash ^= values[i];
    hash *= 1099511628211ull;
  }
  // Multiplying only carries low bits upwards, and the table takes the low bits: mix them all.
  hash ^= hash >> 33;
  hash *= 0xff51afd7ed558ccdull;
  hash ^= hash >> 33;
  hash *= 0xc4ceb9fe1a85ec53ull;
  return hash ^ (hash >> 33);
}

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

}  // namespace

OfflinePlanner::OfflinePlanner(const World& world, const Targets& targets, PlannerSettings settings)
    : world_(&world), targets_(&targets), settings_(settings) {
  const auto& attributes = world.library().attributes();
  value_multipliers_.assign(attributes.size(), 1);
  for (size_t a = attributes.size(); a-- > 0;) {
    value_multipliers_[a] = value_combinations_;
    value_combinations_ *= attributes[a].values.size();
  }
  if (world.entities().size() * value_combinations_ > 0xfffe)
    throw Error(ErrorKind::BadInput, "too many attribute values for the planner's projections", {world.library().file()});
  edges_into_.resize(world.object_count());
  sealed_in_place_.resize(world.object_count());
  home_region_.assign(world.entities().size(), kNoEntity);
  const WorldState initial = world.initial_state();
  for (EntityId id = world.first_object(); id < world.entities().size(); ++id)
    if (const EntityId place = world.place(initial, id); world.entities()[place].kind == EntityKind::Region)
      home_region_[id] = place;
  for (const CompiledMotion& motion : world.motions())
    for (const CompiledEffect& effect : motion.effects) {
      if (!effect.on_contents || effect.attribute != AttributeCode::Place) continue;
      contents_move_from_hand_ = contents_move_from_hand_ &&
                                 std::any_of(motion.conditions.begin(), motion.conditions.end(), [&](const CompiledCondition& held) {
                                   return held.attribute == AttributeCode::Holding && held.op == ConditionOp::Equals &&
                                          held.operands[0].variable == effect.variable;
                                 });
    }
  pour_needs_pick_ = contents_move_from_hand_;
  for (const CompiledMotion& motion : world.motions())
    for (const CompiledEffect& effect : motion.effects) {
      if (effect.variable != motion.effects.front().variable) one_variable_a_motion_ = false;
      if (effect.attribute != AttributeCode::Place) continue;
      const bool reached = effect.value.variable >= 0
                               ? std::any_of(motion.conditions.begin(), motion.conditions.end(),
                                             [&](const CompiledCondition& reach) {
                                               return reach.attribute == AttributeCode::Reaches &&
                                                      reach.operands[0].variable == effect.value.variable;
                                             })
                               : effect.value.literal == kNoEntity ||
                                     world.entities()[effect.value.literal].kind == EntityKind::Region;
      const bool into_container = effect.value.variable < 0 ||
                                  (motion.kinds[effect.value.variable] & kind_bit(EntityKind::Container)) != 0;
      if (into_container && !reached) pour_needs_pick_ = false;
      if (effect.on_contents) {
        const bool hand_value = effect.value.variable >= 0 ? (motion.kinds[effect.value.variable] & kind_bit(EntityKind::Hand)) != 0
                                                            : effect.value.literal != kNoEntity &&
                                                                  world.entities()[effect.value.literal].kind == EntityKind::Hand;
        if ((motion.kinds[effect.variable] & kind_bit(EntityKind::Hand)) || hand_value) one_thing_a_hand_ = false;
        continue;
      }
      if (effect.value.variable < 0) {
        one_thing_a_hand_ = one_thing_a_hand_ && (effect.value.literal == kNoEntity ||
                                                  world.entities()[effect.value.literal].kind != EntityKind::Hand);
        continue;
      }
      const uint8_t into = static_cast<uint8_t>(effect.value.variable);
      if ((motion.kinds[into] & kind_bit(EntityKind::Hand)) == 0) continue;
      one_thing_a_hand_ = one_thing_a_hand_ &&
                          std::any_of(motion.conditions.begin(), motion.conditions.end(), [&](const CompiledCondition& empty) {
                            return empty.variable == into && empty.attribute == AttributeCode::Holding &&
                                   empty.op == ConditionOp::Equals && empty.operands[0].variable < 0 &&
                                   empty.operands[0].literal == kNoEntity;
                          });
    }
  stir_value_.resize(attributes.size());
  for (size_t a = 0; a < attributes.size(); ++a) stir_value_[a].assign(attributes[a].values.size(), true);
  for (const CompiledMotion& motion : world.motions()) {
    const bool stir = motion.effects.size() == 1 && motion.effects.front().on_contents &&
                      motion.effects.front().attribute == AttributeCode::Declared;
    for (const CompiledEffect& effect : motion.effects) {
      if (effect.attribute != AttributeCode::Declared) continue;
      if (effect.value.variable >= 0) stir_value_[effect.declared].assign(stir_value_[effect.declared].size(), false);
      else if (!stir) stir_value_[effect.declared][effect.value.literal] = false;
    }
  }
  plan_bindings();
  for (EntityId id = 0; id < world.entities().size(); ++id)
    if (world.entities()[id].kind == EntityKind::Hand) hands_.push_back(id);
  // Per declared value: the use of the held tool every motion that sets it needs (0: none or mixed).
  tool_use_for_value_.resize(attributes.size());
  for (size_t a = 0; a < attributes.size(); ++a) {
    tool_use_for_value_[a].assign(attributes[a].values.size(), 0);
    for (size_t v = 0; v < attributes[a].values.size(); ++v) {
      std::optional<uint16_t> agreed;
      for (const CompiledMotion& motion : world.motions()) {
        const bool sets = std::any_of(motion.effects.begin(), motion.effects.end(), [&](const CompiledEffect& effect) {
          return effect.attribute == AttributeCode::Declared && effect.declared == a && effect.value.variable < 0 &&
                 effect.value.literal == v;
        });
        if (!sets) continue;
        uint16_t use = 0;
        for (const CompiledCondition& held : motion.conditions) {
          if (held.attribute != AttributeCode::Holding || held.op != ConditionOp::Equals || held.operands[0].variable < 0) continue;
          for (const CompiledCondition& tool : motion.conditions)
            if (tool.variable == held.operands[0].variable && tool.attribute == AttributeCode::Use &&
                tool.op == ConditionOp::Equals && tool.operands[0].variable < 0)
              use = tool.operands[0].literal;
        }
        agreed = (!agreed || *agreed == use) ? use : 0;
      }
      tool_use_for_value_[a][v] = agreed.value_or(0);
      if (tool_use_.size() <= tool_use_for_value_[a][v]) tool_use_.resize(tool_use_for_value_[a][v] + 1, false);
      if (tool_use_for_value_[a][v] != 0) tool_use_[tool_use_for_value_[a][v]] = true;
    }
  }

  pour_container_bit_.assign(world.entities().size(), 0);
  for (EntityId id = world.first_object(); id < world.entities().size() && pour_containers_.size() < 32; ++id) {
    const Entity& thing = world.entities()[id];
    if (thing.kind != EntityKind::Container) continue;
    pour_container_bit_[id] = uint32_t{1} << pour_containers_.size();
    pour_containers_.push_back(id);
  }

  auto fail = [&](const std::string& path, const std::string& message) {
    throw Error(ErrorKind::BadInput, message, Location{targets.file, 0, path});
  };
  const std::string& kitchen = world.environment().file;
  for (size_t s = 0; s < targets.scenes.size(); ++s) {
    const TargetScene& scene = targets.scenes[s];
    if (!scene.relevant || scene.targets.empty()) continue;
    CompiledScene compiled{s, {}, {}};
    for (size_t t = 0; t < scene.targets.size(); ++t) {
      const TargetState& target = scene.targets[t];
      const std::string base = "/scenes/" + std::to_string(s) + "/targets/" + std::to_string(t);
      auto entity = world.find(target.object);
      if (!entity) fail(base + "/object", "'" + target.object + "' is not in the kitchen " + kitchen);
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
            if (!id) fail(path, "'" + value + "' is not in the kitchen " + kitchen);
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
        compiled.checks.push_back(std::move(check));
      }
      if (target.contents) {
        if (thing.kind != EntityKind::Container && thing.kind != EntityKind::Machine)
          fail(base + "/contents", target.object + " is " + std::string(kind_name(thing.kind)) + "; it has no contents");
        Check check{*entity, AttributeCode::Contents, 0, 0, {}, ""};
        std::vector<std::string> names;
        for (size_t m = 0; m < target.contents->size(); ++m) {
          auto id = world.find((*target.contents)[m]);
          if (!id || !world.is_object(*id))
            fail(base + "/contents/" + std::to_string(m), "'" + (*target.contents)[m] + "' is not an object of the kitchen " + kitchen);
          check.members.push_back(*id);
          names.push_back(world.name(*id));
        }
        std::sort(check.members.begin(), check.members.end());
        check.text = thing.name + " contents {" + join(names, ", ") + "}";
        compiled.checks.push_back(std::move(check));
      }
    }
    // Per-object goals for the heuristic: its own place and attribute checks, and being inside
    // a container whose contents are targeted.
    std::vector<std::pair<size_t, std::vector<const Check*>>> by_object;
    auto add_goal = [&](EntityId entity, const Check* check) {
      const size_t object = entity - world.first_object();
      auto found = std::find_if(by_object.begin(), by_object.end(), [&](const auto& item) { return item.first == object; });
      if (found == by_object.end()) found = by_object.insert(by_object.end(), {object, {}});
      found->second.push_back(check);
    };
    for (const Check& check : compiled.checks) {
      if (check.attribute == AttributeCode::Place || check.attribute == AttributeCode::Declared) add_goal(check.entity, &check);
      if (check.attribute == AttributeCode::Contents)
        for (EntityId member : check.members) add_goal(member, &check);
    }
    std::vector<bool> goal_objects(world.entities().size(), false);
    for (const auto& item : by_object) goal_objects[world.first_object() + item.first] = true;
    for (auto& [object, checks] : by_object) {
      build_projection(object);
      std::vector<bool> goal = goal_nodes(object, checks);
      std::vector<bool> may_end_in(world.entities().size(), false);
      for (size_t node = 0; node < goal.size(); ++node)
        if (goal[node]) may_end_in[node / value_combinations_] = true;
      compiled.goals.push_back(costs_to(object, std::move(goal), std::move(may_end_in), nullptr, goal_objects));
    }
    scenes_.push_back(std::move(compiled));
  }
  // Chains: an object's distance through its targets of scene s and then of every later scene, in
  // order (each later target must hold at its own scene's end), built from the last scene back to s.
  // Each chain is built anew with the goal objects of all the scenes it spans: the pours out of a
  // container and its picks are counted apart from the container's own way only when the container
  // is no goal object of the chain, since its own way may already hold those picks (the meat tray
  // picked to go to the Workspace pours the beef out on the way).
  for (size_t s = 0; s < scenes_.size(); ++s) {
    std::vector<bool> chain_objects(world.entities().size(), false);
    for (size_t later = s; later < scenes_.size(); ++later)
      for (const ObjectGoal& goal : scenes_[later].goals) chain_objects[world.first_object() + goal.object] = true;
    std::vector<ObjectGoal> chain;
    for (size_t from = scenes_.size(); from-- > s;)
      for (const ObjectGoal& goal : scenes_[from].goals) {
        auto later = std::find_if(chain.begin(), chain.end(), [&](const ObjectGoal& item) { return item.object == goal.object; });
        ObjectGoal linked =
            costs_to(goal.object, goal.goal, goal.may_end_in, later != chain.end() ? &*later : nullptr, chain_objects);
        if (later != chain.end()) *later = std::move(linked);
        else chain.push_back(std::move(linked));
      }
    scenes_[s].chain = std::move(chain);
  }
  for (size_t s = 0; s < scenes_.size(); ++s)
    for (Check& check : scenes_[s].checks)
      for (size_t p = s; check.attribute == AttributeCode::Declared && check.previous_scene == kNoScene && p-- > 0;)
        for (const Check& earlier : scenes_[p].checks)
          if (earlier.attribute == AttributeCode::Declared && earlier.entity == check.entity && earlier.declared == check.declared) {
            check.previous_scene = p;
            check.previous_value = earlier.value;
          }
  mark_repicks();
}

// A container whose last target (scene k) puts it down (the pan on the stove, scene 2) and out of
// which an object must be poured after a scene j >= k (the seasoning, in the pan at scene 7, goes
// to the rice bowl). Admissible: for a state before scene k, the picks the container's own way
// counts happen by scene k's end; at that end it is in no hand, and the pour after scene j's end
// needs it in one, so there is one more pick after. The object's state at scene j's end is one
// its scene-j targets allow and one reachable in its relaxed graph (a superset of its real ways)
// from where it is now; every relaxed way from there on to its later targets pours it out.
void OfflinePlanner::mark_repicks() {
  const World& world = *world_;
  std::vector<size_t> last_put_down(world.entities().size(), scenes_.size());  // scene, or none
  for (EntityId container : pour_containers_)
    for (size_t s = 0; s < scenes_.size(); ++s)
      for (const Check& check : scenes_[s].checks)
        if (check.entity == container)
          last_put_down[container] =
              check.attribute == AttributeCode::Place && world.entities()[check.value].kind != EntityKind::Hand ? s
                                                                                                               : scenes_.size();
  // Per object, reached_from[n][m]: node m is reachable from node n.
  std::vector<std::vector<std::vector<bool>>> reachability(world.object_count());
  auto reached_from = [&](size_t object) -> const std::vector<std::vector<bool>>& {
    auto& reached = reachability[object];
    if (!reached.empty()) return reached;
    const auto& into = edges_into_[object];
    std::vector<std::vector<uint16_t>> out_of(into.size());
    for (size_t to = 0; to < into.size(); ++to)
      for (const Edge& edge : into[to]) out_of[edge.from].push_back(static_cast<uint16_t>(to));
    reached.assign(into.size(), std::vector<bool>(into.size(), false));
    for (size_t start = 0; start < into.size(); ++start) {
      std::vector<size_t> pending{start};
      reached[start][start] = true;
      while (!pending.empty()) {
        const size_t at = pending.back();
        pending.pop_back();
        for (uint16_t to : out_of[at])
          if (!reached[start][to]) {
            reached[start][to] = true;
            pending.push_back(to);
          }
      }
    }
    return reached;
  };
  for (size_t s = 0; s < scenes_.size(); ++s)
    for (ObjectGoal& chained : scenes_[s].chain) {
      const size_t nodes = edges_into_[chained.object].size();
      chained.repick_bits.assign(nodes, 0);
      for (EntityId container : pour_containers_) {
        // A container of a tool's use: its pick may be the one counted for a missing tool.
        const uint16_t use = world.entities()[container].use;
        const size_t put_down = last_put_down[container];
        if (put_down < s || put_down >= scenes_.size() || (use < tool_use_.size() && tool_use_[use])) continue;
        for (size_t j = put_down; j + 1 < scenes_.size(); ++j) {
          auto here = std::find_if(scenes_[j].goals.begin(), scenes_[j].goals.end(),
                                   [&](const ObjectGoal& item) { return item.object == chained.object; });
          auto after = std::find_if(scenes_[j + 1].chain.begin(), scenes_[j + 1].chain.end(),
                                    [&](const ObjectGoal& item) { return item.object == chained.object; });
          if (here == scenes_[j].goals.end() || after == scenes_[j + 1].chain.end()) continue;
          std::vector<size_t> targets_held;
          for (size_t node = 0; node < here->goal.size(); ++node)
            if (here->goal[node] && after->distance[node] != kFar) targets_held.push_back(node);
          const auto& reached = reached_from(chained.object);
          for (size_t start = 0; start < nodes; ++start)
            if (std::all_of(targets_held.begin(), targets_held.end(), [&](size_t node) {
                  return !reached[start][node] || (after->forced_pours[node] & pour_container_bit_[container]) != 0;
                }))
              chained.repick_bits[start] |= pour_container_bit_[container];
        }
      }
    }
}

void OfflinePlanner::plan_bindings() {
  const World& world = *world_;
  for (const CompiledMotion& motion : world.motions()) {
    std::vector<BindStep> steps;
    std::vector<bool> bound(motion.variable_count, false), checked(motion.conditions.size(), false);
    // Derivations: (target variable, source variable, how).
    std::vector<BindStep> derivations;
    for (const CompiledCondition& condition : motion.conditions) {
      if (condition.op != ConditionOp::Equals || condition.operands[0].variable < 0) continue;
      const uint8_t other = static_cast<uint8_t>(condition.operands[0].variable);
      if (condition.attribute == AttributeCode::Place) derivations.push_back({other, condition.variable, BindStep::PlaceOf, {}});
      if (condition.attribute == AttributeCode::Holding) derivations.push_back({other, condition.variable, BindStep::HeldBy, {}});
    }
    for (size_t count = 0; count < motion.variable_count; ++count) {
      BindStep next;
      bool found = false;
      for (const BindStep& derivation : derivations)
        if (!found && !bound[derivation.variable] && bound[derivation.source]) {
          next = derivation;
          found = true;
        }
      if (!found) {
        // Enumerate the smallest domain, preferring variables others are derived from.
        size_t best_size = std::numeric_limits<size_t>::max();
        for (uint8_t v = 0; v < motion.variable_count; ++v) {
          if (bound[v]) continue;
          bool source = std::any_of(derivations.begin(), derivations.end(), [&](const BindStep& d) {
            return d.source == v && !bound[d.variable];
          });
          size_t size = motion.domains[v].size() * (source ? 1 : 4);
          if (size < best_size) {
            best_size = size;
            next = BindStep{v, 0, BindStep::Enumerate, {}};
          }
        }
      }
      bound[next.variable] = true;
      for (const CompiledEffect& effect : motion.effects)
        if (effect.attribute == AttributeCode::Place && effect.value.variable == next.variable) {
          next.destination = true;
          if (!effect.on_contents && bound[effect.variable]) next.moved = static_cast<int8_t>(effect.variable);
        }
      // Things are put down on the table before they go into other things: regions first.
      next.domain = motion.domains[next.variable];
      if (next.destination)
        std::stable_partition(next.domain.begin(), next.domain.end(),
                              [&](EntityId id) { return world.entities()[id].kind == EntityKind::Region; });
      for (size_t c = 0; c < motion.conditions.size(); ++c) {
        const CompiledCondition& condition = motion.conditions[c];
        bool ready = bound[condition.variable];
        for (uint8_t i = 0; i < condition.operand_count; ++i)
          if (condition.operands[i].variable >= 0) ready = ready && bound[condition.operands[i].variable];
        if (ready && !checked[c]) {
          checked[c] = true;
          next.checks.push_back(static_cast<uint16_t>(c));
        }
      }
      steps.push_back(std::move(next));
    }
    binding_plans_.push_back(std::move(steps));
  }
}

template <typename Visit>
void OfflinePlanner::successors(const WorldState& state, const Relevance& relevance, Visit&& visit) const {
  const World& world = *world_;
  for (size_t m = 0; m < world.motions().size(); ++m) {
    const CompiledMotion& motion = world.motions()[m];
    const std::vector<BindStep>& steps = binding_plans_[m];
    Action action;
    action.motion = static_cast<uint16_t>(m);
    auto bind = [&](auto&& self, size_t depth) -> void {
      if (depth == steps.size()) {
        visit(action);
        return;
      }
      const BindStep& step = steps[depth];
      auto try_value = [&](EntityId value) {
        if (value == kNoEntity || (motion.kinds[step.variable] & kind_bit(world.entities()[value].kind)) == 0) return;
        for (size_t earlier = 0; earlier < depth; ++earlier)
          if (action.binding[steps[earlier].variable] == value) return;
        action.binding[step.variable] = value;
        for (uint16_t c : step.checks)
          if (!world.condition_holds(state, action, motion.conditions[c])) return;
        self(self, depth + 1);
      };
      switch (step.how) {
        case BindStep::Enumerate: {
          // A thing put down goes back to its own region first, if it may go there at all.
          EntityId home = kNoEntity;
          if (step.moved >= 0) {
            home = home_region_[action.binding[step.moved]];
            if (home == kNoEntity || !relevance.destination[home] ||
                std::find(step.domain.begin(), step.domain.end(), home) == step.domain.end())
              home = kNoEntity;
            else
              try_value(home);
          }
          for (EntityId value : step.domain)
            if (value != home && (step.destination ? relevance.destination : relevance.any)[value]) try_value(value);
          break;
        }
        case BindStep::PlaceOf: {
          const EntityId source = action.binding[step.source];
          if (world.is_object(source)) try_value(world.place(state, source));
          break;
        }
        case BindStep::HeldBy: try_value(world.holding(state, action.binding[step.source])); break;
      }
    };
    bind(bind, 0);
  }
}

OfflinePlanner::Relevance OfflinePlanner::relevant_things(const WorldState& state, size_t first) const {
  const World& world = *world_;
  const size_t count = world.entities().size();
  Relevance relevance{std::vector<bool>(count, false), std::vector<bool>(count, false)};
  std::vector<bool>& any = relevance.any;
  std::vector<bool> wanted_values(world.library().attributes().size() * 256, false);
  for (size_t s = first; s < scenes_.size(); ++s)
    for (const Check& check : scenes_[s].checks) {
      any[check.entity] = true;
      if ((check.attribute == AttributeCode::Place || check.attribute == AttributeCode::Holding) && check.value != kNoEntity)
        any[check.value] = true;
      if (check.attribute == AttributeCode::Declared) wanted_values[check.declared * 256 + check.value] = true;
      for (EntityId member : check.members) any[member] = true;
    }
  // A motion is needed when it moves things or sets a value some target wants; the things its
  // use conditions ask for, and the machines it works on, take part.
  for (const CompiledMotion& motion : world.motions()) {
    const bool needed = std::any_of(motion.effects.begin(), motion.effects.end(), [&](const CompiledEffect& effect) {
      return effect.attribute == AttributeCode::Place ||
             (effect.value.variable < 0 && wanted_values[effect.declared * 256 + effect.value.literal]);
    });
    if (!needed) continue;
    const bool sets_values = std::any_of(motion.effects.begin(), motion.effects.end(),
                                         [](const CompiledEffect& effect) { return effect.attribute == AttributeCode::Declared; });
    for (const CompiledCondition& condition : motion.conditions)
      if (condition.attribute == AttributeCode::Use && condition.op == ConditionOp::Equals && condition.operands[0].variable < 0)
        for (EntityId id = world.first_object(); id < count; ++id)
          if (world.entities()[id].use == condition.operands[0].literal) any[id] = true;
    if (sets_values)
      for (uint8_t v = 0; v < motion.variable_count; ++v)
        if (motion.kinds[v] & kind_bit(EntityKind::Machine))
          for (EntityId id : motion.domains[v])
            if (world.entities()[id].kind == EntityKind::Machine) any[id] = true;
  }
  for (EntityId id = 0; id < count; ++id) {
    if (world.entities()[id].kind != EntityKind::Hand) continue;
    any[id] = true;
    if (const EntityId held = world.holding(state, id); held != kNoEntity) any[held] = true;
  }
  // What holds a relevant object is relevant (a cut onion moves only with its board).
  for (EntityId id = world.first_object(); id < count; ++id)
    for (EntityId at = id; any[at] && world.is_object(at);) {
      at = world.place(state, at);
      if (any[at]) break;
      any[at] = true;
    }
  relevance.destination = any;
  // Regions no target names differ only in the hands that reach them: a thing put down in one
  // can be put down in another that every one of those hands reaches instead. So the destinations
  // among them are those no other free region dominates (reached by a strict superset of hands,
  // or by the same hands and earlier by name).
  std::vector<EntityId> free_regions;
  for (EntityId id = 0; id < count; ++id)
    if (world.entities()[id].kind == EntityKind::Region && !any[id]) free_regions.push_back(id);
  std::stable_sort(free_regions.begin(), free_regions.end(), [&](EntityId a, EntityId b) {
    return normalize_label(world.name(a)) < normalize_label(world.name(b));
  });
  auto reached_by = [&](EntityId region) {
    std::vector<bool> hands;
    for (EntityId hand : hands_) hands.push_back(world.reaches(hand, region));
    return hands;
  };
  auto covers = [](const std::vector<bool>& wide, const std::vector<bool>& narrow) {
    for (size_t h = 0; h < wide.size(); ++h)
      if (narrow[h] && !wide[h]) return false;
    return true;
  };
  for (size_t i = 0; i < free_regions.size(); ++i) {
    const std::vector<bool> mine = reached_by(free_regions[i]);
    bool dominated = false;
    for (size_t j = 0; j < free_regions.size() && !dominated; ++j) {
      if (j == i) continue;
      const std::vector<bool> other = reached_by(free_regions[j]);
      dominated = covers(other, mine) && (!covers(mine, other) || j < i);
    }
    relevance.destination[free_regions[i]] = !dominated;
    any[free_regions[i]] = true;  // may be enumerated where it is not a destination (Pick from it)
  }
  return relevance;
}

size_t OfflinePlanner::abstract_node(const WorldState& state, size_t object) const {
  const size_t base = object * world_->stride();
  size_t node = state.values[base] * value_combinations_;
  for (size_t a = 0; a < value_multipliers_.size(); ++a) node += state.values[base + 1 + a] * value_multipliers_[a];
  return node;
}

// The object's own transitions under every motion, every condition on other things dropped
// (a relaxation, so distances are lower bounds on the actions that change the object).
// The type and use conditions on the things a projection edge pins down (the board must be for
// cutting on, the bowl for mixing in) and a hand's reach of a region it works on (the left hand
// cannot pick from the Right storage): fixed by the environment, so keeping them stays a relaxation.
bool OfflinePlanner::fixed_conditions_hold(const CompiledMotion& motion, const std::array<EntityId, kMaxVariables>& forced) const {
  for (const CompiledCondition& condition : motion.conditions) {
    const EntityId node = forced[condition.variable];
    if (condition.attribute == AttributeCode::Reaches) {
      // Fixed when the hand works on a region itself; where a container stands is state, so dropped.
      const CompiledOperand& operand = condition.operands[0];
      const EntityId thing = operand.variable >= 0 ? forced[operand.variable] : operand.literal;
      if (node != kNoEntity && thing != kNoEntity && world_->entities()[thing].kind == EntityKind::Region &&
          !world_->reaches(node, thing))
        return false;
      continue;
    }
    if (node == kNoEntity || (condition.attribute != AttributeCode::Type && condition.attribute != AttributeCode::Use)) continue;
    const Entity& entity = world_->entities()[node];
    const uint16_t actual = condition.attribute == AttributeCode::Type ? static_cast<uint16_t>(entity.kind) : entity.use;
    bool any = false, literal_only = true;
    for (uint8_t i = 0; i < condition.operand_count; ++i) {
      literal_only = literal_only && condition.operands[i].variable < 0;
      any = any || condition.operands[i].literal == actual;
    }
    if (!literal_only) continue;
    if (condition.op == ConditionOp::NotEquals ? any : !any) return false;
  }
  return true;
}

void OfflinePlanner::build_projection(size_t object) {
  auto& into = edges_into_[object];
  if (!into.empty()) return;
  const World& world = *world_;
  const size_t entity_count = world.entities().size();
  const EntityId self = static_cast<EntityId>(world.first_object() + object);
  const Entity& me = world.entities()[self];
  into.resize(entity_count * value_combinations_);
  std::vector<bool> leaves_alone(into.size(), false);  // an own motion takes it out of its place
  const auto& attributes = world.library().attributes();
  std::vector<uint16_t> values(attributes.size());
  for (size_t from = 0; from < into.size(); ++from) {
    const EntityId place = static_cast<EntityId>(from / value_combinations_);
    if (place == self) continue;
    for (size_t a = 0; a < attributes.size(); ++a)
      values[a] = static_cast<uint16_t>(from / value_multipliers_[a] % attributes[a].values.size());
    for (const CompiledMotion& motion : world.motions()) {
      // Changes this object and nothing else (Pick, Place, Cut), or may change several (Pour, Mix, Cook).
      const bool exclusive = std::all_of(motion.effects.begin(), motion.effects.end(), [&](const CompiledEffect& effect) {
        return !effect.on_contents && effect.variable == motion.effects.front().variable;
      });
      for (uint8_t v = 0; v < motion.variable_count; ++v) {
        const bool bound_here = (motion.kinds[v] & kind_bit(me.kind)) != 0;
        const bool inside_here = (motion.kinds[v] & kind_bit(world.entities()[place].kind)) != 0;
        bool node_effects = false, content_effects = false;
        for (const CompiledEffect& effect : motion.effects) {
          if (effect.variable != v) continue;
          (effect.on_contents ? content_effects : node_effects) = true;
        }
        if (!(bound_here && node_effects) && !(inside_here && content_effects)) continue;
        for (int as_content = 0; as_content < 2; ++as_content) {
          if (as_content ? !(inside_here && content_effects) : !(bound_here && node_effects)) continue;
          // forced[w]: the entity variable w must be, given the object's own state.
          std::array<EntityId, kMaxVariables> forced;
          forced.fill(kNoEntity);
          bool possible = true;
          if (as_content) {
            forced[v] = place;
          } else {
            forced[v] = self;
            for (const CompiledCondition& condition : motion.conditions) {
              const CompiledOperand& first = condition.operands[0];
              if (condition.variable == v) {
                uint16_t actual = 0;
                if (condition.attribute == AttributeCode::Place) actual = place;
                else if (condition.attribute == AttributeCode::Declared) actual = values[condition.declared];
                else if (condition.attribute == AttributeCode::Type) actual = static_cast<uint16_t>(me.kind);
                else if (condition.attribute == AttributeCode::Use) actual = me.use;
                else continue;
                if (condition.op == ConditionOp::Equals && first.variable >= 0) {
                  if (condition.attribute != AttributeCode::Place ||
                      (motion.kinds[first.variable] & kind_bit(world.entities()[place].kind)) == 0)
                    possible = false;
                  else
                    forced[first.variable] = place;
                  continue;
                }
                bool any = false, variable_operand = false;
                for (uint8_t i = 0; i < condition.operand_count; ++i) {
                  variable_operand = variable_operand || condition.operands[i].variable >= 0;
                  any = any || (condition.operands[i].variable < 0 && condition.operands[i].literal == actual);
                }
                if (variable_operand) continue;
                if (condition.op == ConditionOp::NotEquals) any = !any;
                possible = possible && any;
              } else if (first.variable == v && condition.op != ConditionOp::NotEquals &&
                         (condition.attribute == AttributeCode::Holding || condition.attribute == AttributeCode::Contents)) {
                // "?hand holding ?object" or "?c contents includes ?object": the object is in that thing.
                if ((motion.kinds[condition.variable] & kind_bit(world.entities()[place].kind)) == 0) possible = false;
                else forced[condition.variable] = place;
              }
            }
          }
          if (!possible || !fixed_conditions_hold(motion, forced)) continue;
          // Apply the effects: a free variable as a new place means every entity of its domain.
          std::vector<EntityId> places{place};
          int destination = -1;  // the variable whose every value is a new place, if any
          std::vector<uint16_t> next_values = values;
          for (const CompiledEffect& effect : motion.effects) {
            if (effect.variable != v || effect.on_contents != bool(as_content)) continue;
            if (effect.attribute == AttributeCode::Declared) {
              next_values[effect.declared] = effect.value.literal;
              continue;
            }
            places.clear();
            if (effect.value.variable < 0) places.push_back(effect.value.literal);
            else if (forced[effect.value.variable] != kNoEntity) places.push_back(forced[effect.value.variable]);
            else {
              destination = effect.value.variable;
              for (EntityId candidate : motion.domains[effect.value.variable])
                if (candidate != self && candidate != forced[v]) places.push_back(candidate);
            }
          }
          size_t value_part = 0;
          for (size_t a = 0; a < attributes.size(); ++a) value_part += next_values[a] * value_multipliers_[a];
          for (EntityId next_place : places) {
            if (destination >= 0) {
              std::array<EntityId, kMaxVariables> chosen = forced;
              chosen[destination] = next_place;
              if (!fixed_conditions_hold(motion, chosen)) continue;
            }
            const size_t to = next_place * value_combinations_ + value_part;
            if (to == from || next_place == self) continue;
            const bool from_hand = world.entities()[place].kind == EntityKind::Hand;
            const bool to_hand = world.entities()[next_place].kind == EntityKind::Hand;
            const Edge::Kind kind = !exclusive ? (as_content && next_place != place ? Edge::Pour : Edge::Shared)
                                    : to_hand  ? Edge::Pick
                                    : from_hand ? Edge::Put
                                               : Edge::Change;
            into[to].push_back(Edge{static_cast<uint16_t>(from), kind});
            if (!as_content && next_place != place) leaves_alone[from] = true;
          }
        }
      }
    }
  }
  // Sealed: no node reachable without leaving the place has an own way out. Backwards from the
  // nodes that do, along the edges that stay in the place.
  std::vector<bool> open = leaves_alone;
  std::vector<size_t> pending;
  for (size_t node = 0; node < open.size(); ++node)
    if (open[node]) pending.push_back(node);
  while (!pending.empty()) {
    const size_t node = pending.back();
    pending.pop_back();
    for (const Edge& edge : into[node])
      if (!open[edge.from] && edge.from / value_combinations_ == node / value_combinations_) {
        open[edge.from] = true;
        pending.push_back(edge.from);
      }
  }
  auto& sealed = sealed_in_place_[object];
  sealed.resize(open.size());
  for (size_t node = 0; node < open.size(); ++node) sealed[node] = !open[node];
}

std::vector<bool> OfflinePlanner::goal_nodes(size_t object, const std::vector<const Check*>& checks) const {
  const EntityId self = static_cast<EntityId>(world_->first_object() + object);
  std::vector<bool> goal(edges_into_[object].size(), false);
  for (size_t node = 0; node < goal.size(); ++node) {
    const EntityId place = static_cast<EntityId>(node / value_combinations_);
    bool holds = place != self;
    for (const Check* check : checks) {
      if (check->attribute == AttributeCode::Contents) holds = holds && place == check->entity;
      else if (check->attribute == AttributeCode::Place) holds = holds && place == check->value;
      else holds = holds && node / value_multipliers_[check->declared] %
                                  world_->library().attributes()[check->declared].values.size() == check->value;
    }
    goal[node] = holds;
  }
  return goal;
}

template <typename Cost>
std::vector<uint8_t> OfflinePlanner::distances_to(size_t object, const std::vector<bool>& goal,
                                                  const std::vector<uint8_t>& initial, Cost&& cost) const {
  const auto& into = edges_into_[object];
  std::vector<uint8_t> distance(into.size(), kFar);
  using Entry = std::pair<unsigned, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (size_t node = 0; node < into.size(); ++node)
    if (goal[node] && initial[node] != kFar) {
      distance[node] = initial[node];
      queue.emplace(initial[node], node);
    }
  // Dijkstra backwards over edges of cost 0 or 1, from goal nodes that start at different costs.
  while (!queue.empty()) {
    const auto [at, node] = queue.top();
    queue.pop();
    if (at != distance[node]) continue;
    for (const Edge& edge : into[node]) {
      const uint8_t step = cost(edge);
      if (step == kFar) continue;
      const unsigned candidate = std::min<unsigned>(at + step, kFar - 1);
      if (candidate >= distance[edge.from]) continue;
      distance[edge.from] = static_cast<uint8_t>(candidate);
      queue.emplace(candidate, edge.from);
    }
  }
  return distance;
}

OfflinePlanner::ObjectGoal OfflinePlanner::costs_to(size_t object, std::vector<bool> goal, std::vector<bool> may_end_in,
                                                    const ObjectGoal* later, const std::vector<bool>& goal_objects) const {
  const std::vector<uint8_t> zero(goal.size(), 0);
  ObjectGoal costs;
  costs.object = object;
  costs.goal = std::move(goal);
  costs.may_end_in = std::move(may_end_in);
  auto kinds = [](std::initializer_list<Edge::Kind> counted) {
    return [counted](const Edge& edge) -> uint8_t {
      return std::find(counted.begin(), counted.end(), edge.kind) != counted.end() ? 1 : 0;
    };
  };
  costs.distance = distances_to(object, costs.goal, later ? later->distance : zero, [](const Edge&) { return 1; });
  costs.exclusive = distances_to(object, costs.goal, later ? later->exclusive : zero, kinds({Edge::Pick, Edge::Put, Edge::Change}));
  costs.picks = distances_to(object, costs.goal, later ? later->picks : zero, kinds({Edge::Pick}));
  costs.changes = distances_to(object, costs.goal, later ? later->changes : zero, kinds({Edge::Change}));
  costs.shared = distances_to(object, costs.goal, later ? later->shared : zero, kinds({Edge::Shared, Edge::Pour}));
  costs.stirs = distances_to(object, costs.goal, later ? later->stirs : zero, kinds({Edge::Shared}));
  // A pour out of a container no goal object is, nor a tool that a pick for a tool use counts.
  costs.pour_picks = distances_to(object, costs.goal, later ? later->pour_picks : zero, [&](const Edge& edge) {
    const EntityId container = static_cast<EntityId>(edge.from / value_combinations_);
    const uint16_t use = world_->entities()[container].use;
    return edge.kind == Edge::Pour && !goal_objects[container] && (use >= tool_use_.size() || !tool_use_[use]) ? 1 : 0;
  });
  // Forced: with the pours out of the container taken away, the goals (and the later ones of a
  // chain) cannot be reached.
  costs.forced_pours.assign(costs.goal.size(), 0);
  costs.without_pours.resize(pour_containers_.size());
  for (size_t k = 0; k < pour_containers_.size(); ++k) {
    const EntityId container = pour_containers_[k];
    const uint16_t use = world_->entities()[container].use;
    if (use >= tool_use_.size() || !tool_use_[use]) costs.pick_bits |= pour_container_bit_[container];
    costs.without_pours[k] = distances_to(object, costs.goal, later ? later->without_pours[k] : zero, [&](const Edge& edge) {
      return edge.kind == Edge::Pour && edge.from / value_combinations_ == container ? kFar : uint8_t{1};
    });
    for (size_t node = 0; node < costs.goal.size(); ++node)
      if (costs.without_pours[k][node] == kFar && costs.distance[node] != kFar)
        costs.forced_pours[node] |= pour_container_bit_[container];
  }
  return costs;
}

bool OfflinePlanner::holds(const WorldState& state, const Check& check) const {
  const World& world = *world_;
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

bool OfflinePlanner::satisfied(const WorldState& state, size_t scene) const {
  for (const CompiledScene& compiled : scenes_)
    if (compiled.index == scene)
      return std::all_of(compiled.checks.begin(), compiled.checks.end(), [&](const Check& check) { return holds(state, check); });
  return true;
}

std::vector<std::string> OfflinePlanner::unmet(const WorldState& state, size_t scene) const {
  const World& world = *world_;
  std::vector<std::string> result;
  for (const CompiledScene& compiled : scenes_) {
    if (compiled.index != scene) continue;
    for (const Check& check : compiled.checks) {
      if (holds(state, check)) continue;
      std::string actual;
      switch (check.attribute) {
        case AttributeCode::Place: actual = "is in " + world.name(world.place(state, check.entity)); break;
        case AttributeCode::Holding: {
          EntityId held = world.holding(state, check.entity);
          actual = held == kNoEntity ? "is empty" : "holds " + world.name(held);
          break;
        }
        case AttributeCode::Declared:
          actual = "is " + world.value_name(check.declared, world.value(state, check.entity, check.declared));
          break;
        default: {
          std::vector<std::string> inside;
          for (EntityId id : world.contents(state, check.entity)) inside.push_back(world.name(id));
          actual = "holds {" + join(inside, ", ") + "}";
        }
      }
      result.push_back(check.text + " wanted; it " + actual);
    }
  }
  return result;
}

std::string OfflinePlanner::scene_name(size_t compiled) const {
  const TargetScene& scene = targets_->scenes[scenes_[compiled].index];
  return "scene " + std::to_string(scenes_[compiled].index + 1) + " (" +
         (scene.description.empty() ? scene.subtitle : scene.description) + ")";
}

unsigned OfflinePlanner::heuristic(const WorldState& state, size_t first, size_t last) const {
  if (first >= last) return 0;
  const World& world = *world_;
  // The whole rest of the recipe (chain), or one scene alone.
  const std::vector<ObjectGoal>& goals = last == scenes_.size() ? scenes_[first].chain : scenes_[first].goals;
  // Tools still to be picked up: a value only a held tool of some use can set (cut: a knife) is
  // wanted and no hand holds such a tool. A thing comes into a hand only by a motion that moves
  // nothing else, so these picks are actions no object's own distance counts.
  std::array<uint16_t, 8> missing_uses{};
  size_t missing = 0;
  for (size_t s = first; s < last; ++s)
    for (const Check& check : scenes_[s].checks) {
      if (check.attribute != AttributeCode::Declared) continue;
      const uint16_t use = tool_use_for_value_[check.declared][check.value];
      if (use == 0 || world.value(state, check.entity, check.declared) == check.value) continue;
      if (std::find(missing_uses.begin(), missing_uses.begin() + missing, use) != missing_uses.begin() + missing) continue;
      const bool held = std::any_of(hands_.begin(), hands_.end(), [&](EntityId hand) {
        const EntityId object = world.holding(state, hand);
        return object != kNoEntity && world.entities()[object].use == use;
      });
      if (!held && missing < missing_uses.size()) missing_uses[missing++] = use;
    }
  auto missing_use = [&](uint16_t use) {
    return std::count(missing_uses.begin(), missing_uses.begin() + missing, use);
  };
  auto is_goal_object = [&](EntityId entity) {
    return std::any_of(goals.begin(), goals.end(),
                       [&](const ObjectGoal& goal) { return goal.object + world.first_object() == entity; });
  };
  // Three bounds, the largest wins. Largest: one object's way and the picks it needs. Additive: the
  // exclusive actions of every object's way (none changes two objects, so they add up), the picks
  // of things no goal object is (each changes only the thing picked), and the shared actions of
  // the object that needs the most of them. Hands: the picks of both kinds, the puts they force,
  // the other exclusive actions and the shared ones.
  unsigned largest = 0, exclusive_sum = 0, shared_largest = 0, pick_sum = 0, change_sum = 0, pour_picks = 0;
  // own_picks: goal objects whose own way still counts a pick of them; a forced pick of one may be
  // that same pick (the meat tray picked to go to the Workspace pours the beef out on the way).
  // repicks: containers to be picked again after their own way (mark_repicks).
  uint32_t forced_pours = 0, forced_picks = 0, own_picks = 0, repicks = 0;
  unsigned stirs_largest = 0;
  std::array<EntityId, 8> sealed_holders{};  // containers to be picked up, not goal objects themselves
  size_t sealed = 0;
  for (const ObjectGoal& goal : goals) {
    const size_t node = abstract_node(state, goal.object);
    const uint8_t distance = goal.distance[node];
    if (distance == kFar) return kUnreachable;
    const EntityId self = static_cast<EntityId>(world.first_object() + goal.object);
    const EntityId holder = world.place(state, self);
    exclusive_sum += goal.exclusive[node];
    pick_sum += goal.picks[node];
    if (goal.picks[node] > 0) own_picks |= pour_container_bit_[self];
    if (!goal.repick_bits.empty()) repicks |= goal.repick_bits[node];
    change_sum += goal.changes[node];
    if (pour_needs_pick_) {
      // The first pour out of a container in a hand now needs no pick.
      const bool held_now = world.is_object(holder) && world.entities()[world.place(state, holder)].kind == EntityKind::Hand;
      pour_picks = std::max<unsigned>(pour_picks, goal.pour_picks[node] - (held_now && goal.pour_picks[node] > 0 ? 1 : 0));
      // Distinct containers that must be picked up: one pick each, whoever is in them.
      forced_picks |= goal.forced_pours[node] & goal.pick_bits & ~(held_now ? pour_container_bit_[holder] : 0);
    }
    // Distinct containers that must be poured out: one pour each.
    forced_pours |= goal.forced_pours[node];
    stirs_largest = std::max<unsigned>(stirs_largest, goal.stirs[node]);
    shared_largest = std::max<unsigned>(shared_largest, goal.shared[node]);
    // Picking this object up is counted by its own distance already.
    unsigned extra = static_cast<unsigned>(missing - missing_use(world.entities()[self].use));
    // Sealed in a container no hand holds, and wanted elsewhere: that container must be picked up
    // (the seasoning leaves its cup only by a Pour from a hand), which moves the object not at all.
    if (contents_move_from_hand_ && world.is_object(holder) && !goal.may_end_in[holder] &&
        sealed_in_place_[goal.object][node] &&
        world.entities()[world.place(state, holder)].kind != EntityKind::Hand &&
        missing_use(world.entities()[holder].use) == 0) {
      ++extra;
      if (!is_goal_object(holder) && sealed < sealed_holders.size() &&
          std::find(sealed_holders.begin(), sealed_holders.begin() + sealed, holder) == sealed_holders.begin() + sealed)
        sealed_holders[sealed++] = holder;
    }
    // A pick needs an empty hand: with every hand holding something other than this object, one
    // of them must first put its thing down.
    if (extra > 0 && std::none_of(hands_.begin(), hands_.end(), [&](EntityId hand) {
          const EntityId object = world.holding(state, hand);
          return object == kNoEntity || object == self;
        }))
      ++extra;
    largest = std::max<unsigned>(largest, distance + extra);
  }
  // Containers to pick up: those sealing an object now, or the pours one object's way needs.
  forced_picks = (forced_picks & ~own_picks) | (pour_needs_pick_ ? repicks : 0);
  unsigned picks = std::max({static_cast<unsigned>(sealed), pour_picks, static_cast<unsigned>(std::popcount(forced_picks))});
  // A pour empties one container, a stir (Mix, Cook) moves nothing: they are different actions.
  const unsigned stirs = std::max(stirs_largest, stir_windows(state, first, last));
  shared_largest = std::max(shared_largest, one_variable_a_motion_ ? static_cast<unsigned>(std::popcount(forced_pours)) + stirs
                                                                    : stirs);
  for (size_t m = 0; m < missing; ++m)
    if (std::none_of(goals.begin(), goals.end(), [&](const ObjectGoal& goal) {
          return world.entities()[goal.object + world.first_object()].use == missing_uses[m];
        }))
      ++picks;
  // Hands: what is picked up is put down again, but for what the hands empty now may hold at the
  // end. So the puts are at least the picks less those hands.
  unsigned hands_bound = 0;
  if (one_thing_a_hand_) {
    const unsigned all_picks = pick_sum + picks;
    const auto empty = static_cast<unsigned>(std::count_if(
        hands_.begin(), hands_.end(), [&](EntityId hand) { return world.holding(state, hand) == kNoEntity; }));
    hands_bound = all_picks + (all_picks > empty ? all_picks - empty : 0) + change_sum + shared_largest;
  }
  // Every hand full of things that are no goal object's: one of them is put down before a pick.
  if (picks > 0 && std::none_of(hands_.begin(), hands_.end(), [&](EntityId hand) {
        const EntityId object = world.holding(state, hand);
        return object == kNoEntity || is_goal_object(object);
      }))
    ++picks;
  return std::max({largest, exclusive_sum + picks + shared_largest, hands_bound});
}

unsigned OfflinePlanner::stir_windows(const WorldState& state, size_t first, size_t last) const {
  struct Window {
    size_t value, start, end;  // value: attribute * 256 + value; scenes start..end
  };
  // Leaving windows out keeps the count a lower bound.
  std::array<Window, 32> windows;
  size_t count = 0;
  for (size_t s = first; s < last; ++s)
    for (const Check& check : scenes_[s].checks) {
      if (check.attribute != AttributeCode::Declared || !stir_value_[check.declared][check.value]) continue;
      // The value at the previous target on this attribute, or now when that scene is done.
      const bool from_now = check.previous_scene == kNoScene || check.previous_scene < first;
      const size_t start = from_now ? first : check.previous_scene + 1;
      const EntityId before = from_now ? world_->value(state, check.entity, check.declared) : check.previous_value;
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

unsigned OfflinePlanner::future_cost(const WorldState& state, size_t scene) const {
  if (scene >= scenes_.size()) return 0;
  unsigned sum = 0;
  for (const ObjectGoal& goal : scenes_[scene].chain) sum += goal.distance[abstract_node(state, goal.object)];
  return sum;
}

PlanResult OfflinePlanner::plan(const WorldState& start, size_t first_scene) const {
  using Mode = PlannerSettings::Mode;
  size_t first = 0;
  while (first < scenes_.size() && scenes_[first].index < first_scene) ++first;
  PlanResult unreachable;
  unreachable.plan.recipe = targets_->recipe;
  if (explain_unreachable(start, first, unreachable)) return unreachable;
  auto joint = [&](size_t budget, unsigned bound) {
    PlanResult result = search(start, first, scenes_.size(), true, {}, budget, bound);
    result.proven_shortest = result.solved;
    return result;
  };
  if (settings_.mode == Mode::Joint) return joint(settings_.max_expansions, kUnreachable);
  const bool lookahead = settings_.mode != Mode::Greedy;
  size_t budget = settings_.max_expansions, spent = 0;
  // Later scenes first get a small share of the budget, then the full share: most are reached with
  // little search, and proving one unreachable from a bad end state costs the most.
  PlanResult result;
  for (size_t divisor : {size_t{16}, size_t{1}}) {
    result = scene_by_scene(start, first, lookahead, budget, false, divisor);
    spent += result.expansions;
    if (result.solved || !lookahead || budget == 0) break;
  }
  result.expansions = spent;
  result.fewest_possible = 0;  // the scene searches' bounds are for one scene each
  if (settings_.mode != Mode::Shortest) return result;
  if (!result.solved) {
    // Lookahead gave up (its backtracks or its shares of the budget ran out), so a plan may still
    // exist: the joint search decides with what is left.
    if (!result.limit_reached || budget == 0) return result;
    PlanResult decided = joint(budget, kUnreachable);
    decided.expansions += spent;
    decided.generated += result.generated;
    return decided;
  }
  shorten_suffixes(start, result, budget);
  // The plan is an upper bound: a joint search for a plan with fewer steps that runs out of states
  // without finding one proves it shortest.
  PlanResult shorter = joint(std::min(budget, settings_.proof_expansions), static_cast<unsigned>(result.plan.steps.size()));
  shorter.expansions += result.expansions;
  shorter.generated += result.generated;
  if (shorter.solved) return shorter;
  result.proven_shortest = !shorter.limit_reached;
  result.fewest_possible = shorter.fewest_possible;
  result.expansions = shorter.expansions;
  result.generated = shorter.generated;
  return result;
}

std::vector<size_t> OfflinePlanner::parked_holds(const std::vector<WorldState>& states, const std::vector<Action>& actions) const {
  const World& world = *world_;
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

void OfflinePlanner::shorten_suffixes(const WorldState& start, PlanResult& result, size_t& budget) const {
  size_t suffix_budget = std::min(budget, settings_.suffix_expansions);
  std::vector<size_t> tried;  // positions searched from since the steps before them last changed
  while (suffix_budget > 0) {
    const std::vector<WorldState> states = states_along(*world_, start, result.actions);
    const std::vector<size_t> positions = parked_holds(states, result.actions);
    const auto untried = std::find_if(positions.begin(), positions.end(), [&](size_t position) {
      return position > 0 && std::find(tried.begin(), tried.end(), position) == tried.end();
    });
    if (untried == positions.end()) return;
    const size_t position = *untried;
    tried.push_back(position);
    size_t scene = 0;
    while (scene < scenes_.size() && static_cast<int>(scenes_[scene].index + 1) != result.plan.steps[position].scene)
      ++scene;
    if (scene == scenes_.size()) continue;  // a step of no searched scene: nothing to search from there
    const PlanResult rest = search(states[position], scene, scenes_.size(), true, {}, suffix_budget,
                                   static_cast<unsigned>(result.actions.size() - position));
    suffix_budget -= std::min(suffix_budget, rest.expansions);
    budget -= std::min(budget, rest.expansions);
    result.expansions += rest.expansions;
    result.generated += rest.generated;
    if (!rest.solved) continue;
    result.plan.steps.resize(position);
    result.actions.resize(position);
    result.plan.steps.insert(result.plan.steps.end(), rest.plan.steps.begin(), rest.plan.steps.end());
    result.actions.insert(result.actions.end(), rest.actions.begin(), rest.actions.end());
    // The steps after `position` changed, and with them the states a later search would start from.
    std::erase_if(tried, [&](size_t earlier) { return earlier > position; });
  }
}

PlanResult OfflinePlanner::scene_by_scene(const WorldState& start, size_t scene, bool lookahead, size_t& budget,
                                          bool after_end_state, size_t share_divisor) const {
  PlanResult total;
  total.plan.recipe = targets_->recipe;
  if (scene == scenes_.size()) {
    total.solved = true;
    return total;
  }
  if (explain_unreachable(start, scene, total)) return total;
  std::vector<WorldState> excluded;
  PlanResult failure;
  bool gave_up = true;  // tried every end state allowed, and the scenes after failed from each
  for (size_t attempt = 0; attempt <= (lookahead ? settings_.max_backtracks : 0); ++attempt) {
    // A scene after an end state the previous scene can exchange gets a share of the budget only:
    // proving it unreachable from a bad end state (the cut onion poured in with the seasoning)
    // can take millions of states, which the previous scene's next end states need more.
    const size_t allowed =
        lookahead && after_end_state ? budget / (settings_.max_backtracks + 1) / share_divisor : budget;
    PlanResult part = search(start, scene, scene + 1, lookahead, excluded, allowed, kUnreachable);
    budget -= std::min(budget, part.expansions);
    total.expansions += part.expansions;
    total.generated += part.generated;
    if (!part.solved) {
      // Keep the deeper failure of a later scene unless this scene itself cannot be reached.
      if (failure.failed_scene == 0 || part.limit_reached) failure = std::move(part);
      gave_up = false;
      break;
    }
    WorldState end = states_along(*world_, start, part.actions).back();
    PlanResult rest = scene_by_scene(end, scene + 1, lookahead, budget, true, share_divisor);
    total.expansions += rest.expansions;
    total.generated += rest.generated;
    if (rest.solved || !lookahead) {
      rest.plan.steps.insert(rest.plan.steps.begin(), part.plan.steps.begin(), part.plan.steps.end());
      rest.actions.insert(rest.actions.begin(), part.actions.begin(), part.actions.end());
      rest.expansions = total.expansions;
      rest.generated = total.generated;
      rest.plan.recipe = targets_->recipe;
      return rest;
    }
    if (failure.failed_scene == 0 || rest.failed_scene > failure.failed_scene || rest.limit_reached) failure = std::move(rest);
    if (failure.limit_reached && budget == 0) {
      gave_up = false;
      break;
    }
    excluded.push_back(std::move(end));
  }
  if (gave_up && lookahead) {
    failure.limit_reached = true;
    failure.reason += "; gave up after " + std::to_string(settings_.max_backtracks + 1) + " end states of " +
                      scene_name(scene) + ", so no plan is not proven";
  }
  failure.expansions = total.expansions;
  failure.generated = total.generated;
  failure.solved = false;
  return failure;
}

// A target no sequence of motions can reach, even with everything else ignored, is reported as such.
bool OfflinePlanner::explain_unreachable(const WorldState& start, size_t first, PlanResult& result) const {
  const World& world = *world_;
  const size_t last = scenes_.size();
  for (size_t s = first; s < last; ++s)
    for (const ObjectGoal& goal : scenes_[s].goals)
      if (goal.distance[abstract_node(start, goal.object)] == kFar) {
        const EntityId entity = static_cast<EntityId>(world.first_object() + goal.object);
        std::vector<std::string> wanted, now;
        for (const Check& check : scenes_[s].checks) {
          if (check.entity == entity) wanted.push_back(check.text);
          if (check.attribute == AttributeCode::Contents &&
              std::find(check.members.begin(), check.members.end(), entity) != check.members.end())
            wanted.push_back(world.name(entity) + " in " + world.name(check.entity));
        }
        now.push_back("in " + world.name(world.place(start, entity)));
        for (size_t a = 0; a < world.library().attributes().size(); ++a)
          now.push_back(world.library().attributes()[a].name + " " + world.value_name(a, world.value(start, entity, a)));
        result.failed_scene = static_cast<int>(scenes_[s].index + 1);
        result.reason = scene_name(s) + ": target " + join(wanted, ", ") + " is unreachable: no sequence of the " +
                        "library's motions leads " + world.name(entity) + " there from where it is now (" +
                        join(now, ", ") + ")";
        return true;
      }

  return false;
}

PlanResult OfflinePlanner::search(const WorldState& start, size_t first, size_t last, bool prune_dead_ends,
                                  const std::vector<WorldState>& excluded, size_t budget, unsigned bound) const {
  const World& world = *world_;
  PlanResult result;
  result.plan.recipe = targets_->recipe;
  auto advance = [&](const WorldState& state, size_t scene) {
    while (scene < last && std::all_of(scenes_[scene].checks.begin(), scenes_[scene].checks.end(),
                                       [&](const Check& check) { return holds(state, check); }))
      ++scene;
    return scene;
  };

  struct Node {
    uint32_t parent;
    uint16_t g;
    uint16_t scene;
    bool closed;
    Action action;
  };
  struct Open {
    unsigned f, h, future;
    uint32_t order, node;
    bool operator<(const Open& other) const {  // priority_queue pops the largest: invert
      if (f != other.f) return f > other.f;
      if (h != other.h) return h > other.h;
      if (future != other.future) return future > other.future;
      return order > other.order;
    }
  };
  const size_t width = start.values.size();
  std::vector<uint16_t> arena;
  std::vector<Node> nodes;
  std::vector<uint32_t> table(1 << 12, 0);
  std::priority_queue<Open> open;
  uint32_t order = 0;

  auto state_of = [&](uint32_t node) { return arena.data() + size_t(node) * width; };
  auto lookup = [&](const uint16_t* values, uint32_t scene) -> uint32_t& {
    size_t mask = table.size() - 1;
    for (size_t slot = hash_values(values, width, scene) & mask;; slot = (slot + 1) & mask) {
      uint32_t& entry = table[slot];
      if (entry == 0) return entry;
      const Node& node = nodes[entry - 1];
      if (node.scene == scene && std::equal(values, values + width, state_of(entry - 1))) return entry;
    }
  };
  auto grow = [&] {
    std::vector<uint32_t> old(table.size() * 2, 0);
    table.swap(old);
    for (uint32_t entry : old)
      if (entry) lookup(state_of(entry - 1), nodes[entry - 1].scene) = entry;
  };
  auto add = [&](const WorldState& state, uint32_t scene, uint32_t parent, uint16_t g, const Action& action) {
    uint32_t& entry = lookup(state.values.data(), scene);
    if (entry && nodes[entry - 1].g <= g) return;
    const unsigned h = heuristic(state, scene, last);
    if (h == kUnreachable || g + h > settings_.max_depth) return;
    if (g + h >= bound) return;
    if (prune_dead_ends && scene < scenes_.size() && last != scenes_.size() &&
        heuristic(state, scene, scenes_.size()) == kUnreachable)
      return;
    const unsigned future = prune_dead_ends ? future_cost(state, scene) : 0;
    if (entry) {
      // Found a shorter way: the heuristic is admissible but not always consistent, so a closed
      // state is opened again and the first plan taken from the open list stays the shortest.
      Node& known = nodes[entry - 1];
      known.closed = false;
      known.g = g;
      known.parent = parent;
      known.action = action;
      open.push(Open{g + h, h, future, order++, entry - 1});
      return;
    }
    arena.insert(arena.end(), state.values.begin(), state.values.end());
    nodes.push_back(Node{parent, g, static_cast<uint16_t>(scene), false, action});
    entry = static_cast<uint32_t>(nodes.size());
    open.push(Open{g + h, h, future, order++, entry - 1});
    ++result.generated;
    if (nodes.size() * 2 > table.size()) grow();
  };

  const Relevance relevance = relevant_things(start, first);
  add(start, static_cast<uint32_t>(advance(start, first)), std::numeric_limits<uint32_t>::max(), 0, Action{});
  uint32_t best = 0;  // the node that got furthest (scenes, then closest by heuristic)
  unsigned best_h = kUnreachable;
  WorldState current, next;
  current.values.resize(width);
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    Node& node = nodes[top.node];
    if (node.closed || top.f != node.g + top.h) continue;
    node.closed = true;
    // Every plan passes through an open state whose f is at most its length: none is shorter than the least f open.
    result.fewest_possible = std::max<size_t>(result.fewest_possible, top.f);
    if (node.scene > nodes[best].scene || (node.scene == nodes[best].scene && top.h < best_h)) {
      best = top.node;
      best_h = top.h;
    }
    if (node.scene == last &&
        std::none_of(excluded.begin(), excluded.end(), [&](const WorldState& state) {
          return std::equal(state.values.begin(), state.values.end(), state_of(top.node));
        })) {
      std::vector<uint32_t> path;
      for (uint32_t at = top.node; nodes[at].parent != std::numeric_limits<uint32_t>::max(); at = nodes[at].parent)
        path.push_back(at);
      std::reverse(path.begin(), path.end());
      Validator validator(world);
      for (uint32_t at : path) {
        PlanStep step = validator.to_step(nodes[at].action);
        step.scene = static_cast<int>(scenes_[nodes[nodes[at].parent].scene].index + 1);
        result.plan.steps.push_back(std::move(step));
        result.actions.push_back(nodes[at].action);
      }
      result.solved = true;
      return result;
    }
    if (result.expansions++ >= budget) {
      result.limit_reached = true;
      break;
    }
    std::copy(state_of(top.node), state_of(top.node) + width, current.values.begin());
    const uint32_t parent = top.node;
    const uint16_t g = static_cast<uint16_t>(node.g + 1);
    const uint32_t scene = node.scene;
    successors(current, relevance, [&](const Action& action) {
      next.values = current.values;
      world.apply(current, action, next);
      add(next, static_cast<uint32_t>(advance(next, scene)), parent, g, action);
    });
  }
  if (!result.limit_reached && bound != kUnreachable) result.fewest_possible = bound;
  const size_t stuck = nodes.empty() ? first : nodes[best].scene;
  result.failed_scene = static_cast<int>(scenes_[std::min(stuck, last - 1)].index + 1);
  WorldState closest;
  if (!nodes.empty()) closest.values.assign(state_of(best), state_of(best) + width);
  std::string misses = nodes.empty() ? "" : join(unmet(closest, scenes_[std::min(stuck, last - 1)].index), "; ");
  result.reason = scene_name(std::min(stuck, last - 1)) + ": targets unreachable " +
                  (result.limit_reached ? "within the search limit of " + std::to_string(settings_.max_expansions) + " states in all"
                                        : "from every state that satisfies the scenes before it (" +
                                              std::to_string(result.expansions) + " states searched)") +
                  (misses.empty() ? "" : "; the closest state misses: " + misses);
  return result;
}

}  // namespace foonkb::task
