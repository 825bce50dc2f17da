#include "planner/task/offline/relaxation.h"

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <queue>
#include <utility>

#include "src/model/error.h"

namespace foonkb::task::offline {

Relaxation::Relaxation(const World& world, const LibraryPremises& premises, std::vector<bool> projected)
    : world_(&world), premises_(&premises), projected_(std::move(projected)) {
  const auto& attributes = world.library().attributes();
  projected_.resize(attributes.size(), true);
  value_multipliers_.assign(attributes.size(), 0);
  for (size_t a = attributes.size(); a-- > 0;) {
    if (!projected_[a]) continue;
    value_multipliers_[a] = value_combinations_;
    value_combinations_ *= attributes[a].values.size();
  }
  if (world.entities().size() * value_combinations_ > 0xfffe)
    throw Error(ErrorKind::BadInput, "too many attribute values for the planner's projections", {world.library().file()});
  edges_into_.resize(world.object_count());
  sealed_in_place_.resize(world.object_count());
  pour_container_bit_.assign(world.entities().size(), 0);
  for (EntityId id = world.first_object(); id < world.entities().size() && pour_containers_.size() < 32; ++id) {
    if (world.entities()[id].kind != EntityKind::Container) continue;
    pour_container_bit_[id] = uint32_t{1} << pour_containers_.size();
    pour_containers_.push_back(id);
  }
}

size_t Relaxation::abstract_node(const WorldState& state, size_t object) const {
  const size_t base = object * world_->stride();
  size_t node = state.values[base] * value_combinations_;
  for (size_t a = 0; a < value_multipliers_.size(); ++a) node += state.values[base + 1 + a] * value_multipliers_[a];
  return node;
}

uint16_t Relaxation::value_at(size_t node, size_t declared) const {
  if (!projected_[declared]) return 0;
  return static_cast<uint16_t>(node / value_multipliers_[declared] % world_->library().attributes()[declared].values.size());
}

// The type and use conditions on the things an edge pins down (the board must be for cutting on,
// the bowl for mixing in) and a hand's reach of a region it works on (the left hand cannot pick
// from the Right storage): the environment fixes them, so keeping them stays a relaxation.
bool Relaxation::fixed_conditions_hold(const CompiledMotion& motion, const std::array<EntityId, kMaxVariables>& forced) const {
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

void Relaxation::build_projection(size_t object) {
  auto& into = edges_into_[object];
  if (!into.empty()) return;
  const World& world = *world_;
  const EntityId self = static_cast<EntityId>(world.first_object() + object);
  into.resize(node_count());
  std::vector<bool> leaves_alone(into.size(), false);  // an own motion takes it out of its place
  const auto& attributes = world.library().attributes();
  std::vector<uint16_t> values(attributes.size());
  for (size_t from = 0; from < into.size(); ++from) {
    if (place_at(from) == self) continue;
    for (size_t a = 0; a < attributes.size(); ++a) values[a] = value_at(from, a);
    for (const CompiledMotion& motion : world.motions()) add_motion_edges(object, motion, from, values, leaves_alone);
  }
  mark_sealed(object, leaves_alone);
}

// The edges out of `from` (the object's place and `values`) by one motion, the object bound to
// one of its variables or inside the thing bound to it.
void Relaxation::add_motion_edges(size_t object, const CompiledMotion& motion, size_t from,
                                  const std::vector<uint16_t>& values, std::vector<bool>& leaves_alone) {
  const World& world = *world_;
  auto& into = edges_into_[object];
  const EntityId self = static_cast<EntityId>(world.first_object() + object);
  const Entity& me = world.entities()[self];
  const EntityId place = place_at(from);
  const auto& attributes = world.library().attributes();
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
            else if (condition.attribute == AttributeCode::Declared && !projected_[condition.declared]) continue;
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
          if (projected_[effect.declared]) next_values[effect.declared] = effect.value.literal;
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

// Sealed: no node reachable without leaving the place has an own way out. Backwards from the
// nodes that do, along the edges that stay in the place.
void Relaxation::mark_sealed(size_t object, const std::vector<bool>& leaves_alone) {
  const auto& into = edges_into_[object];
  std::vector<bool> open = leaves_alone;
  std::vector<size_t> pending;
  for (size_t node = 0; node < open.size(); ++node)
    if (open[node]) pending.push_back(node);
  while (!pending.empty()) {
    const size_t node = pending.back();
    pending.pop_back();
    for (const Edge& edge : into[node])
      if (!open[edge.from] && place_at(edge.from) == place_at(node)) {
        open[edge.from] = true;
        pending.push_back(edge.from);
      }
  }
  auto& sealed = sealed_in_place_[object];
  sealed.resize(open.size());
  for (size_t node = 0; node < open.size(); ++node) sealed[node] = !open[node];
}

template <typename Cost>
std::vector<uint8_t> Relaxation::distances_to(size_t object, const std::vector<bool>& goal,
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

ObjectGoal Relaxation::costs_to(size_t object, std::vector<bool> goal, std::vector<bool> may_end_in, const ObjectGoal* later,
                                const std::vector<bool>& goal_objects) const {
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
    const EntityId container = place_at(edge.from);
    return edge.kind == Edge::Pour && !goal_objects[container] && !premises_->is_tool_use(world_->entities()[container].use)
               ? 1
               : 0;
  });
  // Forced: with the pours out of the container taken away, the goals (and the later ones of a
  // chain) cannot be reached.
  costs.forced_pours.assign(costs.goal.size(), 0);
  costs.without_pours.resize(pour_containers_.size());
  for (size_t k = 0; k < pour_containers_.size(); ++k) {
    const EntityId container = pour_containers_[k];
    if (!premises_->is_tool_use(world_->entities()[container].use)) costs.pick_bits |= pour_container_bit_[container];
    costs.without_pours[k] = distances_to(object, costs.goal, later ? later->without_pours[k] : zero, [&](const Edge& edge) {
      return edge.kind == Edge::Pour && place_at(edge.from) == container ? kFar : uint8_t{1};
    });
    for (size_t node = 0; node < costs.goal.size(); ++node)
      if (costs.without_pours[k][node] == kFar && costs.distance[node] != kFar)
        costs.forced_pours[node] |= pour_container_bit_[container];
  }
  return costs;
}

std::vector<std::vector<bool>> Relaxation::reachability(size_t object) const {
  const auto& into = edges_into_[object];
  std::vector<std::vector<uint16_t>> out_of(into.size());
  for (size_t to = 0; to < into.size(); ++to)
    for (const Edge& edge : into[to]) out_of[edge.from].push_back(static_cast<uint16_t>(to));
  std::vector<std::vector<bool>> reached(into.size(), std::vector<bool>(into.size(), false));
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
}

}  // namespace foonkb::task::offline
