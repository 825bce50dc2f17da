#include "planner/llm/plan_prompt.h"

#include <sstream>

#include "planner/llm/prompt_file.h"
#include "planner/task/json_input.h"
#include "src/model/input_file.h"
#include "src/model/text.h"

namespace foonkb::llm {

using nlohmann::json;
using task::EntityKind;

namespace {

std::string kinds_text(task::KindMask kinds) {
  std::string text;
  for (int kind = 0; kind < task::kEntityKinds; ++kind)
    if (kinds & task::kind_bit(static_cast<EntityKind>(kind)))
      text += (text.empty() ? "" : " or ") + std::string(task::kind_name(static_cast<EntityKind>(kind)));
  return text;
}

std::string operand_text(const task::Motion& motion, const task::Operand& operand) {
  return operand.variable >= 0 ? motion.variables[operand.variable].name : operand.literal;
}

std::string condition_text(const task::Motion& motion, const task::Condition& condition) {
  std::string text = motion.variables[condition.variable].name + " " + condition.attribute;
  switch (condition.op) {
    case task::ConditionOp::Equals: return text + " = " + operand_text(motion, condition.operands.at(0));
    case task::ConditionOp::NotEquals: return text + " is not " + operand_text(motion, condition.operands.at(0));
    case task::ConditionOp::Includes: return text + " include " + operand_text(motion, condition.operands.at(0));
    case task::ConditionOp::OneOf: {
      std::string options;
      for (const task::Operand& operand : condition.operands)
        options += (options.empty() ? "" : ", ") + operand_text(motion, operand);
      return text + " is one of " + options;
    }
  }
  return text;
}

std::string effect_text(const task::Motion& motion, const task::Effect& effect) {
  std::string node = motion.variables[effect.variable].name;
  return (effect.on_contents ? "everything in " + node + " gets " : node + " gets ") + effect.attribute + " = " +
         operand_text(motion, effect.value);
}

// Every part the prompt uses, checked when the file is read so a broken file fails naming the part.
json load_prompt_data() {
  return load_prompt_file("plan.json", "LLM planner prompt file",
                          {{"actions", "attributes", "targets", "examples", "schema", "request", "scene_request"},
                           {"kitchen", "targets"}});
}

// data/prompts/plan.json ($FOONKB_DATA_DIR/prompts/plan.json), read once.
const json& prompt_data() {
  static const json data = load_prompt_data();
  return data;
}

// Worked examples in other kitchens, in the reply format, so the model sees the argument order,
// the scene numbers and the hand discipline (free a hand before picking again).
std::string few_shot_examples() {
  const json& data = prompt_data();
  std::string text = data["user"]["examples"].get<std::string>();
  const json& examples = data["few_shot"];
  for (size_t i = 0; i < examples.size(); ++i)
    text += "\nExample " + std::to_string(i + 1) + ":\nKitchen: " + examples[i]["kitchen"].get<std::string>() +
            "\nTargets: " + examples[i]["targets"].get<std::string>() + "\nReply:\n" + examples[i]["reply"].dump() + "\n";
  return text;
}

}  // namespace

std::string foon_background() { return prompt_data()["system"]["background"].get<std::string>(); }

std::string describe_motions(const task::MotionLibrary& library) {
  std::ostringstream text;
  for (const task::Motion& motion : library.motions()) {
    text << "- " << motion.name << "(";
    for (size_t v = 0; v < motion.variables.size(); ++v)
      text << (v ? ", " : "") << motion.variables[v].name << ": " << kinds_text(motion.variables[v].kinds);
    text << ")";
    if (!motion.description.empty()) text << ": " << motion.description;
    text << "\n  requires: ";
    for (size_t c = 0; c < motion.conditions.size(); ++c)
      text << (c ? "; " : "") << condition_text(motion, motion.conditions[c]);
    if (motion.conditions.empty()) text << "nothing";
    text << "\n  effects: ";
    for (size_t e = 0; e < motion.effects.size(); ++e) text << (e ? "; " : "") << effect_text(motion, motion.effects[e]);
    text << "\n";
  }
  return text.str();
}

std::string describe_kitchen(const task::World& world, const task::WorldState& state) {
  const auto& entities = world.entities();
  const auto& attributes = world.library().attributes();
  std::ostringstream text;
  for (task::EntityId id = 0; id < entities.size(); ++id) {
    const task::Entity& entity = entities[id];
    text << "- " << entity.name << " (" << task::kind_name(entity.kind);
    if (entity.use != 0) {
      // "cut" reads "to cut with"; a use with its own preposition ("mix in", "cut on") stands alone.
      const std::string& use = world.use_name(entity.use);
      text << ", to " << use << (use.find(' ') == std::string::npos ? " with" : "");
    }
    text << ")";
    if (entity.kind == EntityKind::Hand) {
      task::EntityId held = world.holding(state, id);
      text << ": holding " << (held == task::kNoEntity ? "nothing (empty)" : world.name(held));
    }
    if (world.is_object(id)) {
      text << ": place " << world.name(world.place(state, id));
      for (size_t a = 0; a < attributes.size(); ++a)
        text << ", " << attributes[a].name << " " << world.value_name(a, world.value(state, id, a));
    }
    if (entity.kind == EntityKind::Container || entity.kind == EntityKind::Machine) {
      auto inside = world.contents(state, id);
      text << ", contents ";
      if (inside.empty()) text << "empty";
      for (size_t i = 0; i < inside.size(); ++i) text << (i ? " and " : "") << world.name(inside[i]);
    }
    text << "\n";
  }
  return text.str();
}

namespace {

void describe_scene(std::ostringstream& text, const task::TargetScene& scene, size_t number) {
  text << "Scene " << number;
  if (!scene.subtitle.empty()) text << " (subtitle \"" << scene.subtitle << "\")";
  if (!scene.description.empty()) text << ": " << scene.description;
  if (!scene.relevant || scene.targets.empty()) {
    text << "\n  no targets (not a cooking step)\n";
    return;
  }
  text << "\n";
  for (const task::TargetState& target : scene.targets) {
    text << "  - " << target.object << ":";
    for (size_t a = 0; a < target.attributes.size(); ++a)
      text << (a ? "," : "") << " " << target.attributes[a].first << " " << target.attributes[a].second;
    if (target.contents) {
      text << (target.attributes.empty() ? "" : ",") << " contents exactly ";
      text << join(*target.contents, ", ");
    }
    text << "\n";
  }
}

// The user message around its kitchen, targets and closing request.
PlanPrompt prompt_of(const task::World& world, const task::WorldState& state, const task::Targets& targets,
                     const std::string& targets_text, const std::string& request, const nlohmann::json& reply_schema) {
  PlanPrompt prompt;
  prompt.system = system_message(prompt_data()["system"]);
  const json& parts = prompt_data()["user"];
  const std::string targets_heading =
      filled(parts["targets"].get<std::string>(), "recipe", targets.title.empty() ? targets.recipe : targets.title);
  std::ostringstream user;
  user << parts["actions"].get<std::string>() << "\n"
       << describe_motions(world.library()) << "\n" << parts["attributes"].get<std::string>() << "\n"
       << describe_kitchen(world, state) << "\n" << targets_heading << "\n"
       << targets_text << "\n" << few_shot_examples() << "\n" << parts["schema"].get<std::string>() << "\n"
       << reply_schema.dump(2) << "\n\n" << request;
  prompt.user = user.str();
  return prompt;
}

}  // namespace

std::string describe_targets(const task::Targets& targets) {
  std::ostringstream text;
  for (size_t s = 0; s < targets.scenes.size(); ++s) describe_scene(text, targets.scenes[s], s + 1);
  return text.str();
}

PlanPrompt plan_prompt(const task::World& world, const task::Targets& targets, const nlohmann::json& reply_schema) {
  return prompt_of(world, world.initial_state(), targets, describe_targets(targets),
                   prompt_data()["user"]["request"].get<std::string>(), reply_schema);
}

PlanPrompt scene_prompt(const task::World& world, const task::WorldState& state, const task::Targets& targets,
                        size_t scene, const nlohmann::json& reply_schema) {
  std::ostringstream text;
  describe_scene(text, targets.scenes.at(scene), scene + 1);
  return prompt_of(world, state, targets, text.str(),
                   filled(prompt_data()["user"]["scene_request"].get<std::string>(), "scene", std::to_string(scene + 1)),
                   reply_schema);
}

}  // namespace foonkb::llm
