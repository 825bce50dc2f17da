#include "planner/task/offline/successors.h"

#include <algorithm>
#include <limits>

#include "planner/task/offline/problem.h"
#include "src/model/identity.h"

namespace foonkb::task::offline {

SuccessorGenerator::SuccessorGenerator(const World& world) : world_(&world) {
  for (const CompiledMotion& motion : world.motions()) binding_plans_.push_back(plan_binding(motion));
  home_region_.assign(world.entities().size(), kNoEntity);
  const WorldState initial = world.initial_state();
  for (EntityId id = world.first_object(); id < world.entities().size(); ++id)
    if (const EntityId place = world.place(initial, id); world.entities()[place].kind == EntityKind::Region)
      home_region_[id] = place;
}

std::vector<SuccessorGenerator::BindStep> SuccessorGenerator::plan_binding(const CompiledMotion& motion) const {
  const World& world = *world_;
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
  return steps;
}

void SuccessorGenerator::generate(const WorldState& state, const Relevance& relevance, std::vector<Action>& actions) const {
  actions.clear();
  for (size_t m = 0; m < world_->motions().size(); ++m) {
    if (!relevance.motions[m]) continue;
    Action action;
    action.motion = static_cast<uint16_t>(m);
    bind(state, relevance, m, 0, action, actions);
  }
}

void SuccessorGenerator::bind(const WorldState& state, const Relevance& relevance, size_t m, size_t depth, Action& action,
                              std::vector<Action>& actions) const {
  const World& world = *world_;
  const CompiledMotion& motion = world.motions()[m];
  const std::vector<BindStep>& steps = binding_plans_[m];
  if (depth == steps.size()) {
    if (world.form_allows(action) && world.unreached_spot(state, action) == kNoEntity && !world.refusal(action) &&
        world.enclosed_in_itself(state, action) == kNoEntity)
      actions.push_back(action);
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
    bind(state, relevance, m, depth + 1, action, actions);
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
}

std::vector<bool> needed_motions(const World& world, const std::vector<bool>& applies, std::vector<bool> accepted) {
  const auto& motions = world.motions();
  const auto& attributes = world.library().attributes();
  auto accept_all_but = [&](size_t attribute, int except) {
    for (size_t v = 0; v < attributes[attribute].values.size(); ++v)
      if (static_cast<int>(v) != except) accepted[attribute * 256 + v] = true;
  };
  std::vector<bool> needed(motions.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t m = 0; m < motions.size(); ++m) {
      if (needed[m] || !applies[m]) continue;
      needed[m] = std::any_of(motions[m].effects.begin(), motions[m].effects.end(), [&](const CompiledEffect& effect) {
        return effect.attribute != AttributeCode::Declared || effect.value.variable >= 0 ||
               accepted[effect.declared * 256 + effect.value.literal];
      });
      if (!needed[m]) continue;
      grew = true;
      for (const CompiledCondition& condition : motions[m].conditions) {
        if (condition.attribute != AttributeCode::Declared) continue;
        const bool literal = std::all_of(condition.operands.begin(), condition.operands.begin() + condition.operand_count,
                                         [](const CompiledOperand& operand) { return operand.variable < 0; });
        if (!literal) accept_all_but(condition.declared, -1);
        else if (condition.op == ConditionOp::NotEquals) accept_all_but(condition.declared, condition.operands[0].literal);
        else
          for (uint8_t o = 0; o < condition.operand_count; ++o) accepted[condition.declared * 256 + condition.operands[o].literal] = true;
      }
    }
  }
  return needed;
}


Relevance relevant_things(const Problem& problem, const WorldState& state, size_t first) {
  const World& world = problem.world;
  const size_t count = world.entities().size();
  Relevance relevance{std::vector<bool>(count, false), std::vector<bool>(count, false)};
  std::vector<bool>& any = relevance.any;
  std::vector<bool> wanted_values(world.library().attributes().size() * 256, false);
  for (size_t s = first; s < problem.scenes.size(); ++s)
    for (const Check& check : problem.scenes[s].checks) {
      any[check.entity] = true;
      if ((check.attribute == AttributeCode::Place || check.attribute == AttributeCode::Holding) && check.value != kNoEntity)
        any[check.value] = true;
      if (check.attribute == AttributeCode::Declared) wanted_values[check.declared * 256 + check.value] = true;
      for (EntityId member : check.members) any[member] = true;
    }
  relevance.motions = needed_motions(world, problem.premises.applies, wanted_values);
  // The things a needed motion's use conditions ask for, and the machines it works on, take part.
  for (size_t m = 0; m < world.motions().size(); ++m) {
    if (!relevance.motions[m]) continue;
    const CompiledMotion& motion = world.motions()[m];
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
  for (EntityId hand : problem.hands) {
    any[hand] = true;
    if (const EntityId held = world.holding(state, hand); held != kNoEntity) any[held] = true;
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
    for (EntityId hand : problem.hands) hands.push_back(world.reaches(hand, region));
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

}  // namespace foonkb::task::offline
