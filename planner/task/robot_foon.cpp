#include "planner/task/robot_foon.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "planner/task/stored_plan.h"
#include "planner/task/validator.h"
#include "src/model/content_hash.h"
#include "src/model/error.h"

namespace foonkb::task {
namespace {

ObjectNode node_of(const World& world, const WorldState& state, EntityId id) {
  ObjectNode node{world.name(id), {}, -1};
  const Entity& entity = world.entities()[id];
  if (entity.kind == EntityKind::Hand) {
    const EntityId held = world.holding(state, id);
    node.states.push_back(held == kNoEntity ? foonkb::State{"empty", {}, "", -1} : foonkb::State{"holding", {}, world.name(held), -1});
    return node;
  }
  if (!world.is_object(id)) return node;  // a region is a place, never changed
  for (size_t a = 0; a < world.library().attributes().size(); ++a) {
    const std::string& value = world.value_name(a, world.value(state, id, a));
    if (value != world.library().attributes()[a].values.front()) node.states.push_back(foonkb::State{value, {}, "", -1});
  }
  node.states.push_back(foonkb::State{"in", {}, world.name(world.place(state, id)), -1});
  if (entity.kind == EntityKind::Container || entity.kind == EntityKind::Machine) {
    std::vector<std::string> inside;
    for (EntityId content : world.contents(state, id)) inside.push_back(world.name(content));
    if (!inside.empty()) node.states.push_back(foonkb::State{"contains", inside, "", -1});
  }
  return node;
}

}  // namespace

Recipe plan_to_recipe(const World& world, const Plan& plan, const Targets* targets, const PlanProvenance& provenance) {
  Validator validator(world);
  Recipe recipe;
  const std::string name = plan.recipe.empty() ? "plan" : plan.recipe;
  const std::string text = plan_to_text(plan, world.library());
  const Environment& kitchen = world.environment();
  const std::string kitchen_key = kitchen_hash(kitchen);
  recipe.source = Source{"plan", name, provenance.targets_file, content_hash(name + "\n" + kitchen_key + "\n" + text), ""};
  nlohmann::ordered_json details;
  details["recipe"] = name;
  details["targets"] = provenance.targets_file;
  StoredPlan stored;
  stored.recipe = name;
  stored.kitchen = kitchen_name(kitchen);
  stored.kitchen_file = kitchen.file;
  stored.kitchen_hash = kitchen_key;
  stored.planner = provenance.planner;
  stored.model = provenance.model;
  stored.time = provenance.time;
  stored.steps = plan.steps.size();
  if (targets) stored.targets = targets->to_json();
  stored.plan = nlohmann::json::parse(plan_to_json(plan, world.library()));
  write_stored_plan(details, stored);
  recipe.source.details_json = details.dump();

  WorldState state = world.initial_state();
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    auto resolved = validator.resolve(plan.steps[i], i);
    if (auto* failure = std::get_if<StepFailure>(&resolved))
      throw Error(ErrorKind::BadInput, failure->message, Location{"", 0, "", static_cast<int>(i)});
    const Action action = std::get<Action>(resolved);
    const CompiledMotion& motion = world.motions()[action.motion];
    // The touched things: bound variables, then what the effects change inside them.
    std::vector<EntityId> touched(action.binding.begin(), action.binding.begin() + motion.variable_count);
    for (const CompiledEffect& effect : motion.effects)
      if (effect.on_contents)
        for (EntityId content : world.contents(state, action.binding[effect.variable]))
          if (std::find(touched.begin(), touched.end(), content) == touched.end()) touched.push_back(content);
    WorldState after = state;
    if (auto failure = validator.step(after, action, i))
      throw Error(ErrorKind::BadInput, failure->message, Location{"", 0, "", static_cast<int>(i)});
    FunctionalUnit unit;
    unit.motion = world.library().motions()[action.motion].name;
    for (size_t t = 0; t < touched.size(); ++t) {
      if (world.entities()[touched[t]].kind == EntityKind::Region) continue;
      const bool in_motion = t < 2;  // the manipulated thing and the hand (the first two variables)
      unit.inputs.push_back(UnitObject{node_of(world, state, touched[t]), in_motion, std::nullopt});
      unit.outputs.push_back(UnitObject{node_of(world, after, touched[t]), in_motion, std::nullopt});
    }
    UnitSpan span;
    span.position = static_cast<int>(i);
    const int scene = plan.steps[i].scene;
    if (targets && scene >= 1 && static_cast<size_t>(scene) <= targets->scenes.size()) {
      const TargetScene& source = targets->scenes[scene - 1];
      span.start_seconds = source.start;
      span.end_seconds = source.end;
      span.start_raw = std::to_string(source.start);
      span.end_raw = std::to_string(source.end);
    }
    recipe.units.push_back(UnitOccurrence{std::move(unit), span});
    state = std::move(after);
  }
  return recipe;
}

}  // namespace foonkb::task
