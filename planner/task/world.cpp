#include "planner/task/world.h"

#include <algorithm>

#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/text.h"

namespace foonkb::task {
World::World(const MotionLibrary& library, const Environment& environment)
    : library_(&library), environment_(&environment), uses_{""} {
  auto add = [&](const std::string& name, EntityKind kind, uint16_t use, PhysicalForm form) {
    by_name_.emplace(normalize_label(name), static_cast<EntityId>(entities_.size()));
    entities_.push_back(Entity{name, kind, use, form});
  };
  auto intern_use = [&](const std::string& use) -> uint16_t {
    if (use.empty()) return 0;
    auto found = std::find(uses_.begin(), uses_.end(), use);
    if (found != uses_.end()) return static_cast<uint16_t>(found - uses_.begin());
    uses_.push_back(use);
    return static_cast<uint16_t>(uses_.size() - 1);
  };
  for (const Hand& hand : environment.hands) add(hand.name, EntityKind::Hand, 0, PhysicalForm::Solid);
  for (const Region& region : environment.regions) add(region.name, EntityKind::Region, 0, PhysicalForm::Solid);
  first_object_ = static_cast<EntityId>(entities_.size());
  for (const EnvironmentObject& object : environment.objects)
    add(object.name, object.kind, intern_use(object.use), object.form);
  if (entities_.size() >= kNoEntity) throw Error(ErrorKind::BadInput, "too many things in the kitchen", {environment.file});

  reach_.assign(environment.hands.size() * entities_.size(), false);
  for (size_t h = 0; h < environment.hands.size(); ++h) {
    const Hand& hand = environment.hands[h];
    for (const Region& region : environment.regions) {
      bool reached = !hand.reaches;
      for (const std::string& name : hand.reaches.value_or(std::vector<std::string>{}))
        reached = reached || normalize_label(name) == normalize_label(region.name);
      if (reached) reach_[h * entities_.size() + *find(region.name)] = true;
    }
  }

  spot_reach_.assign(environment.hands.size() * object_count(), true);
  for (size_t o = 0; o < environment.objects.size(); ++o) {
    const EnvironmentObject& object = environment.objects[o];
    if (!object.reached_by) continue;
    for (size_t h = 0; h < environment.hands.size(); ++h) {
      bool reached = false;
      for (const std::string& name : *object.reached_by)
        reached = reached || normalize_label(name) == normalize_label(environment.hands[h].name);
      spot_reach_[h * object_count() + o] = reached;
    }
  }

  const auto& attributes = library.attributes();
  stride_ = 1 + attributes.size();
  initial_.values.assign(object_count() * stride_, 0);
  for (size_t o = 0; o < environment.objects.size(); ++o) {
    const EnvironmentObject& object = environment.objects[o];
    initial_.values[o * stride_] = *find(object.place);  // the environment checked it exists
    for (size_t a = 0; a < attributes.size(); ++a) {
      const std::string value = Environment::attribute(object, attributes[a].name);
      auto found = std::find(attributes[a].values.begin(), attributes[a].values.end(), value);
      initial_.values[o * stride_ + 1 + a] =
          found == attributes[a].values.end() ? 0 : static_cast<uint16_t>(found - attributes[a].values.begin());
    }
  }

  auto declared_index = [&](const std::string& name) {
    for (size_t a = 0; a < attributes.size(); ++a)
      if (attributes[a].name == name) return static_cast<uint8_t>(a);
    return uint8_t{0};
  };
  auto code = [](const std::string& name) {
    if (name == "place") return AttributeCode::Place;
    if (name == "holding") return AttributeCode::Holding;
    if (name == "contents") return AttributeCode::Contents;
    if (name == "type") return AttributeCode::Type;
    if (name == "use") return AttributeCode::Use;
    if (name == "reaches") return AttributeCode::Reaches;
    return AttributeCode::Declared;
  };
  for (const Motion& motion : library.motions()) {
    if (motion.variables.size() > kMaxVariables)
      throw Error(ErrorKind::BadInput, motion.name + " has more than " + std::to_string(kMaxVariables) + " variables",
                  {library.file()});
    CompiledMotion compiled;
    compiled.variable_count = static_cast<uint8_t>(motion.variables.size());
    for (size_t v = 0; v < motion.variables.size(); ++v) {
      compiled.kinds[v] = motion.variables[v].kinds;
      for (EntityId id = 0; id < entities_.size(); ++id)
        if (motion.variables[v].kinds & kind_bit(entities_[id].kind)) compiled.domains[v].push_back(id);
      std::stable_sort(compiled.domains[v].begin(), compiled.domains[v].end(), [&](EntityId a, EntityId b) {
        return normalize_label(entities_[a].name) < normalize_label(entities_[b].name);
      });
    }
    auto literal = [&](AttributeCode attribute, uint8_t declared, const Operand& operand, const std::string& path) {
      CompiledOperand result;
      if (operand.variable >= 0) {
        result.variable = static_cast<int8_t>(operand.variable);
        return result;
      }
      const std::string& text = operand.literal;
      switch (attribute) {
        case AttributeCode::Place:
        case AttributeCode::Holding:
        case AttributeCode::Contents:
        case AttributeCode::Reaches: {
          if (text == "empty") {
            result.literal = kNoEntity;
            break;
          }
          auto id = find(text);
          if (!id)
            throw Error(ErrorKind::BadInput, "'" + text + "' is not in the kitchen " + environment.file + suggestion(text),
                        {library.file(), 0, path});
          result.literal = *id;
          break;
        }
        case AttributeCode::Type: result.literal = static_cast<uint16_t>(parse_object_kind(text).value_or(EntityKind::Machine)); break;
        case AttributeCode::Use: result.literal = intern_use(text); break;
        case AttributeCode::Declared: {
          const auto& values = attributes[declared].values;
          result.literal = static_cast<uint16_t>(std::find(values.begin(), values.end(), text) - values.begin());
          break;
        }
      }
      return result;
    };
    for (const Condition& condition : motion.conditions) {
      CompiledCondition compiled_condition;
      compiled_condition.variable = static_cast<uint8_t>(condition.variable);
      compiled_condition.attribute = code(condition.attribute);
      compiled_condition.declared = declared_index(condition.attribute);
      compiled_condition.op = condition.op;
      if (condition.operands.size() > kMaxOperands)
        throw Error(ErrorKind::BadInput, "more than " + std::to_string(kMaxOperands) + " values", {library.file(), 0, condition.path});
      compiled_condition.operand_count = static_cast<uint8_t>(condition.operands.size());
      for (size_t i = 0; i < condition.operands.size(); ++i)
        compiled_condition.operands[i] =
            literal(compiled_condition.attribute, compiled_condition.declared, condition.operands[i], condition.path);
      compiled.conditions.push_back(compiled_condition);
    }
    for (const Effect& effect : motion.effects) {
      CompiledEffect compiled_effect;
      compiled_effect.variable = static_cast<uint8_t>(effect.variable);
      compiled_effect.on_contents = effect.on_contents;
      compiled_effect.attribute = code(effect.attribute);
      compiled_effect.declared = declared_index(effect.attribute);
      compiled_effect.value = literal(compiled_effect.attribute, compiled_effect.declared, effect.value, effect.path);
      compiled.effects.push_back(compiled_effect);
    }
    motions_.push_back(std::move(compiled));
  }

  for (const MotionRefusal& refusal : environment.refusals) {
    const int motion = library.motion_index(refusal.motion);
    const std::optional<EntityId> hand = find(refusal.hand), object = find(refusal.object);
    const std::optional<EntityId> location = refusal.location.empty() ? std::optional<EntityId>(kNoEntity) : find(refusal.location);
    if (motion < 0 || !hand || !object || !location)
      throw Error(ErrorKind::BadInput,
                  "a refusal of " + refusal.motion + " " + refusal.object + " (" + refusal.hand + ") names what the kitchen or library lacks",
                  {environment.file});
    refusals_.push_back(CompiledRefusal{static_cast<uint16_t>(motion), *hand, *object, *location, &refusal});
  }
}

const MotionRefusal* World::find_refusal(const Action& action) const {
  const Manipulation& manipulation = library_->motions()[action.motion].manipulation;
  if (manipulation.hand < 0 || manipulation.object < 0) return nullptr;
  for (const CompiledRefusal& refusal : refusals_)
    if (refusal.motion == action.motion && refusal.hand == action.binding[manipulation.hand] &&
        refusal.object == action.binding[manipulation.object] &&
        (refusal.location == kNoEntity || (manipulation.location >= 0 && refusal.location == action.binding[manipulation.location])))
      return refusal.source;
  return nullptr;
}

std::optional<EntityId> World::find(std::string_view name) const {
  auto found = by_name_.find(normalize_label(name));
  if (found == by_name_.end()) return std::nullopt;
  return found->second;
}

std::string World::suggestion(std::string_view name) const {
  std::vector<std::string> names;
  for (const Entity& entity : entities_) names.push_back(entity.name);
  return did_you_mean(name, names);
}

const std::string& World::name(EntityId id) const {
  static const std::string nothing = "nothing";
  return id < entities_.size() ? entities_[id].name : nothing;
}

const std::string& World::value_name(size_t declared, uint16_t value) const {
  return library_->attributes()[declared].values[value];
}

EntityId World::holding(const WorldState& state, EntityId hand) const {
  for (size_t o = 0, n = object_count(); o < n; ++o)
    if (state.values[o * stride_] == hand) return static_cast<EntityId>(first_object_ + o);
  return kNoEntity;
}

std::vector<EntityId> World::contents(const WorldState& state, EntityId holder) const {
  std::vector<EntityId> result;
  for (size_t o = 0, n = object_count(); o < n; ++o)
    if (state.values[o * stride_] == holder) result.push_back(static_cast<EntityId>(first_object_ + o));
  return result;
}

EntityId World::region_of(const WorldState& state, EntityId thing) const {
  // Bounded by the object count: a plan may nest containers into a cycle (bowl in pan in bowl).
  for (size_t depth = 0; is_object(thing) && depth <= object_count(); ++depth) thing = place(state, thing);
  return thing != kNoEntity && entities_[thing].kind == EntityKind::Region ? thing : kNoEntity;
}

EntityId World::standing_object(const WorldState& state, EntityId thing) const {
  // Bounded like region_of.
  for (size_t depth = 0; is_object(thing) && depth <= object_count(); ++depth) {
    const EntityId at = place(state, thing);
    if (at != kNoEntity && entities_[at].kind == EntityKind::Region) return thing;
    thing = at;
  }
  return kNoEntity;
}

bool World::reaches_spot(const WorldState& state, EntityId hand, EntityId object) const {
  if (!is_object(object) || place(state, object) != place(initial_, object)) return true;
  return spot_reach_[size_t(hand) * object_count() + (object - first_object_)];
}


bool World::condition_holds(const WorldState& state, const Action& action, const CompiledCondition& condition) const {
  const EntityId node = action.binding[condition.variable];
  auto operand = [&](const CompiledOperand& item) -> uint16_t {
    return item.variable >= 0 ? action.binding[item.variable] : item.literal;
  };
  if (condition.attribute == AttributeCode::Contents) {
    if (condition.op == ConditionOp::Includes) {
      const EntityId inside = operand(condition.operands[0]);
      return is_object(inside) && place(state, inside) == node;
    }
    bool empty = true;
    for (size_t o = 0, n = object_count(); o < n && empty; ++o) empty = state.values[o * stride_] != node;
    return condition.op == ConditionOp::Equals ? empty : !empty;
  }
  if (condition.attribute == AttributeCode::Reaches) {
    const EntityId region = region_of(state, operand(condition.operands[0]));
    return region != kNoEntity && reaches(node, region);
  }
  uint16_t actual = 0;
  switch (condition.attribute) {
    case AttributeCode::Place: actual = place(state, node); break;
    case AttributeCode::Holding: actual = holding(state, node); break;
    case AttributeCode::Type: actual = static_cast<uint16_t>(entities_[node].kind); break;
    case AttributeCode::Use: actual = entities_[node].use; break;
    case AttributeCode::Declared: actual = value(state, node, condition.declared); break;
    case AttributeCode::Contents:
    case AttributeCode::Reaches: break;
  }
  switch (condition.op) {
    case ConditionOp::Equals: return actual == operand(condition.operands[0]);
    case ConditionOp::NotEquals: return actual != operand(condition.operands[0]);
    case ConditionOp::OneOf:
      for (uint8_t i = 0; i < condition.operand_count; ++i)
        if (actual == operand(condition.operands[i])) return true;
      return false;
    case ConditionOp::Includes: return false;
  }
  return false;
}

EntityId World::grasped(const Action& action) const {
  const Manipulation& manipulation = library_->motions()[action.motion].manipulation;
  if (manipulation.kind != ManipulationKind::Grasp || manipulation.object < 0) return kNoEntity;
  return action.binding[manipulation.object];
}

bool World::form_allows(const Action& action) const {
  const EntityId object = grasped(action);
  return object == kNoEntity || entities_[object].form == PhysicalForm::Solid;
}

EntityId World::unreached_spot(const WorldState& state, const Action& action) const {
  const Manipulation& manipulation = library_->motions()[action.motion].manipulation;
  if (manipulation.hand < 0) return kNoEntity;
  const EntityId hand = action.binding[manipulation.hand];
  for (int role : {manipulation.object, manipulation.location}) {
    if (role < 0) continue;
    const EntityId standing = standing_object(state, action.binding[role]);
    if (standing != kNoEntity && !reaches_spot(state, hand, standing)) return standing;
  }
  return kNoEntity;
}

EntityId World::enclosed_in_itself(const WorldState& state, const Action& action) const {
  for (const CompiledEffect& effect : motions_[action.motion].effects) {
    if (effect.attribute != AttributeCode::Place) continue;
    const EntityId to = effect.value.variable >= 0 ? action.binding[effect.value.variable] : effect.value.literal;
    const EntityId node = action.binding[effect.variable];
    // What moves is the node, or its contents: a cycle when the destination is, or lies inside, one of them.
    size_t depth = 0;
    for (EntityId at = to; is_object(at) && depth <= object_count(); at = place(state, at), ++depth)
      if (effect.on_contents ? place(state, at) == node : at == node) return at;
  }
  return kNoEntity;
}

bool World::holds(const WorldState& state, const Action& action) const {
  if (!form_allows(action) || unreached_spot(state, action) != kNoEntity || refusal(action) ||
      enclosed_in_itself(state, action) != kNoEntity)
    return false;
  for (const CompiledCondition& condition : motions_[action.motion].conditions)
    if (!condition_holds(state, action, condition)) return false;
  return true;
}

void World::apply(const WorldState& before, const Action& action, WorldState& after) const {
  for (const CompiledEffect& effect : motions_[action.motion].effects) {
    const uint16_t value = effect.value.variable >= 0 ? action.binding[effect.value.variable] : effect.value.literal;
    const size_t offset = effect.attribute == AttributeCode::Place ? 0 : 1 + effect.declared;
    const EntityId node = action.binding[effect.variable];
    if (!effect.on_contents) {
      after.values[(node - first_object_) * stride_ + offset] = value;
      continue;
    }
    // Contents are read from `before`, so that one effect's moves do not feed the next.
    for (size_t o = 0, n = object_count(); o < n; ++o)
      if (before.values[o * stride_] == node) after.values[o * stride_ + offset] = value;
  }
}

}  // namespace foonkb::task
