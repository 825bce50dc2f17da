#include "planner/task/offline/library_premises.h"

#include <algorithm>
#include <optional>

namespace foonkb::task::offline {
namespace {

bool needs_held(const CompiledMotion& motion, uint8_t variable) {
  return std::any_of(motion.conditions.begin(), motion.conditions.end(), [&](const CompiledCondition& held) {
    return held.attribute == AttributeCode::Holding && held.op == ConditionOp::Equals &&
           held.operands[0].variable == variable;
  });
}

bool needs_reached(const CompiledMotion& motion, int8_t variable) {
  return std::any_of(motion.conditions.begin(), motion.conditions.end(), [&](const CompiledCondition& reach) {
    return reach.attribute == AttributeCode::Reaches && reach.operands[0].variable == variable;
  });
}

bool needs_empty(const CompiledMotion& motion, uint8_t hand) {
  return std::any_of(motion.conditions.begin(), motion.conditions.end(), [&](const CompiledCondition& empty) {
    return empty.variable == hand && empty.attribute == AttributeCode::Holding && empty.op == ConditionOp::Equals &&
           empty.operands[0].variable < 0 && empty.operands[0].literal == kNoEntity;
  });
}

// Whether some thing of this kitchen can fill every variable as its type and fixed use ask: a motion
// that needs a tool the kitchen lacks never applies, so it cannot break a premise.
bool applies_in_kitchen(const World& world, const CompiledMotion& motion) {
  for (uint8_t v = 0; v < motion.variable_count; ++v) {
    const bool fillable = std::any_of(motion.domains[v].begin(), motion.domains[v].end(), [&](EntityId candidate) {
      return std::all_of(motion.conditions.begin(), motion.conditions.end(), [&](const CompiledCondition& condition) {
        return condition.variable != v || condition.attribute != AttributeCode::Use || condition.op != ConditionOp::Equals ||
               condition.operands[0].variable >= 0 || world.entities()[candidate].use == condition.operands[0].literal;
      });
    });
    if (!fillable) return false;
  }
  return true;
}

std::vector<const CompiledMotion*> applicable_motions(const World& world, const std::vector<bool>& applies) {
  std::vector<const CompiledMotion*> motions;
  for (size_t m = 0; m < world.motions().size(); ++m)
    if (applies[m]) motions.push_back(&world.motions()[m]);
  return motions;
}

void check_moves(const World& world, const std::vector<const CompiledMotion*>& motions, LibraryPremises& premises) {
  auto literal_kind_is = [&](EntityId literal, EntityKind kind) {
    return literal != kNoEntity && world.entities()[literal].kind == kind;
  };
  for (const CompiledMotion* applicable : motions)
    for (const CompiledEffect& effect : applicable->effects)
      if (effect.on_contents && effect.attribute == AttributeCode::Place)
        premises.contents_move_from_hand = premises.contents_move_from_hand && needs_held(*applicable, effect.variable);
  premises.pour_needs_pick = premises.contents_move_from_hand;
  for (const CompiledMotion* applicable : motions) {
    const CompiledMotion& motion = *applicable;
    for (const CompiledEffect& effect : motion.effects) {
      if (effect.variable != motion.effects.front().variable) premises.one_variable_a_motion = false;
      if (effect.attribute != AttributeCode::Place) continue;
      const bool reached = effect.value.variable >= 0
                               ? needs_reached(motion, effect.value.variable)
                               : effect.value.literal == kNoEntity || literal_kind_is(effect.value.literal, EntityKind::Region);
      const bool into_container = effect.value.variable < 0 ||
                                  (motion.kinds[effect.value.variable] & kind_bit(EntityKind::Container)) != 0;
      if (into_container && !reached) premises.pour_needs_pick = false;
      if (effect.on_contents) {
        const bool hand_value = effect.value.variable >= 0
                                    ? (motion.kinds[effect.value.variable] & kind_bit(EntityKind::Hand)) != 0
                                    : literal_kind_is(effect.value.literal, EntityKind::Hand);
        if ((motion.kinds[effect.variable] & kind_bit(EntityKind::Hand)) || hand_value) premises.one_thing_a_hand = false;
        continue;
      }
      if (effect.value.variable < 0) {
        premises.one_thing_a_hand = premises.one_thing_a_hand && !literal_kind_is(effect.value.literal, EntityKind::Hand);
        continue;
      }
      const uint8_t into = static_cast<uint8_t>(effect.value.variable);
      if ((motion.kinds[into] & kind_bit(EntityKind::Hand)) == 0) continue;
      premises.one_thing_a_hand = premises.one_thing_a_hand && needs_empty(motion, into);
    }
  }
}

void find_stir_values(const World& world, const std::vector<const CompiledMotion*>& motions, LibraryPremises& premises) {
  const auto& attributes = world.library().attributes();
  premises.stir_value.resize(attributes.size());
  for (size_t a = 0; a < attributes.size(); ++a) premises.stir_value[a].assign(attributes[a].values.size(), true);
  for (const CompiledMotion* applicable : motions) {
    const CompiledMotion& motion = *applicable;
    const bool stir = motion.effects.size() == 1 && motion.effects.front().on_contents &&
                      motion.effects.front().attribute == AttributeCode::Declared;
    for (const CompiledEffect& effect : motion.effects) {
      if (effect.attribute != AttributeCode::Declared) continue;
      std::vector<bool>& values = premises.stir_value[effect.declared];
      if (effect.value.variable >= 0) values.assign(values.size(), false);
      else if (!stir) values[effect.value.literal] = false;
    }
  }
}

// The use of the tool a motion needs held, when it names one by a literal; 0 otherwise.
uint16_t held_tool_use(const CompiledMotion& motion) {
  uint16_t use = 0;
  for (const CompiledCondition& held : motion.conditions) {
    if (held.attribute != AttributeCode::Holding || held.op != ConditionOp::Equals || held.operands[0].variable < 0) continue;
    for (const CompiledCondition& tool : motion.conditions)
      if (tool.variable == held.operands[0].variable && tool.attribute == AttributeCode::Use &&
          tool.op == ConditionOp::Equals && tool.operands[0].variable < 0)
        use = tool.operands[0].literal;
  }
  return use;
}

void find_tool_uses(const World& world, const std::vector<const CompiledMotion*>& motions, LibraryPremises& premises) {
  const auto& attributes = world.library().attributes();
  premises.tool_use_for_value.resize(attributes.size());
  for (size_t a = 0; a < attributes.size(); ++a) {
    std::vector<uint16_t>& uses = premises.tool_use_for_value[a];
    uses.assign(attributes[a].values.size(), 0);
    for (size_t v = 0; v < attributes[a].values.size(); ++v) {
      std::optional<uint16_t> agreed;
      for (const CompiledMotion* applicable : motions) {
        const CompiledMotion& motion = *applicable;
        const bool sets = std::any_of(motion.effects.begin(), motion.effects.end(), [&](const CompiledEffect& effect) {
          return effect.attribute == AttributeCode::Declared && effect.declared == a && effect.value.variable < 0 &&
                 effect.value.literal == v;
        });
        if (!sets) continue;
        const uint16_t use = held_tool_use(motion);
        agreed = (!agreed || *agreed == use) ? use : 0;
      }
      uses[v] = agreed.value_or(0);
      if (premises.tool_use.size() <= uses[v]) premises.tool_use.resize(uses[v] + 1, false);
      if (uses[v] != 0) premises.tool_use[uses[v]] = true;
    }
  }
}

}  // namespace

LibraryPremises check_premises(const World& world) {
  LibraryPremises premises;
  for (const CompiledMotion& motion : world.motions()) premises.applies.push_back(applies_in_kitchen(world, motion));
  const std::vector<const CompiledMotion*> motions = applicable_motions(world, premises.applies);
  check_moves(world, motions, premises);
  find_stir_values(world, motions, premises);
  find_tool_uses(world, motions, premises);
  return premises;
}

}  // namespace foonkb::task::offline
