#include "planner/llm/plan_prompt.h"

#include <sstream>

namespace foonkb::llm {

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

// A worked example in a different kitchen, in the reply format, so the model sees the argument
// order, the scene numbers and the hand discipline (free a hand before picking again).
const char* kFewShotExample = R"(Example (a different kitchen, for the format only):
Kitchen: Left hand holds nothing; Right hand holds nothing; carrot (ingredient) in Left storage, status whole;
cutting board (container) in Workspace; knife (tool to cut with) in Right storage; spatula (tool to stir with)
in Right storage; stove (machine) in Workspace; pot (container) on stove.
Targets: scene 1: carrot status cut. Scene 2: carrot in pot, status cooked.
Reply:
{"thoughts": "Scene 1: the carrot must lie on the cutting board and be cut with the knife held in the right hand; the knife goes back so the hand is free. Scene 2: pour the board's contents into the pot on the stove and cook with the spatula.",
 "steps": [
  {"scene": 1, "motion": "Pick", "arguments": ["carrot", "Left hand", "Left storage"]},
  {"scene": 1, "motion": "Place", "arguments": ["carrot", "Left hand", "cutting board"]},
  {"scene": 1, "motion": "Pick", "arguments": ["knife", "Right hand", "Right storage"]},
  {"scene": 1, "motion": "Cut", "arguments": ["carrot", "Right hand", "knife", "cutting board"]},
  {"scene": 1, "motion": "Place", "arguments": ["knife", "Right hand", "Right storage"]},
  {"scene": 2, "motion": "Pick", "arguments": ["cutting board", "Left hand", "Workspace"]},
  {"scene": 2, "motion": "Pour", "arguments": ["cutting board", "Left hand", "pot"]},
  {"scene": 2, "motion": "Place", "arguments": ["cutting board", "Left hand", "Workspace"]},
  {"scene": 2, "motion": "Pick", "arguments": ["spatula", "Right hand", "Right storage"]},
  {"scene": 2, "motion": "Cook", "arguments": ["pot", "Right hand", "spatula", "stove"]}]})";

}  // namespace

std::string foon_background() {
  return "Background: a FOON (functional object-oriented network) describes cooking as functional units. "
         "A functional unit has input object nodes (objects in given states), one motion node (what is done) "
         "and output object nodes (the same objects in their new states). An object node names an object "
         "and its attributes: where it is (place), what a hand holds, what a container contains, and its "
         "cooking status (whole, cut, mixed, cooked ...). A dual-arm robot executes cooking tasks as a "
         "sequence of functional units. Its motions are functional units with variables such as ?object, "
         "?hand and ?location: an action binds every variable to a thing in the kitchen, the input nodes "
         "then say what must hold before the action (preconditions) and the output nodes what holds after "
         "it (effects).";
}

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

std::string describe_targets(const task::Targets& targets) {
  std::ostringstream text;
  for (size_t s = 0; s < targets.scenes.size(); ++s) {
    const task::TargetScene& scene = targets.scenes[s];
    text << "Scene " << s + 1;
    if (!scene.subtitle.empty()) text << " (subtitle \"" << scene.subtitle << "\")";
    if (!scene.description.empty()) text << ": " << scene.description;
    if (!scene.relevant || scene.targets.empty()) {
      text << "\n  no targets (not a cooking step)\n";
      continue;
    }
    text << "\n";
    for (const task::TargetState& target : scene.targets) {
      text << "  - " << target.object << ":";
      for (size_t a = 0; a < target.attributes.size(); ++a)
        text << (a ? "," : "") << " " << target.attributes[a].first << " " << target.attributes[a].second;
      if (target.contents) {
        text << (target.attributes.empty() ? "" : ",") << " contents exactly ";
        for (size_t i = 0; i < target.contents->size(); ++i) text << (i ? ", " : "") << (*target.contents)[i];
      }
      text << "\n";
    }
  }
  return text.str();
}

PlanPrompt plan_prompt(const task::World& world, const task::Targets& targets, const nlohmann::json& reply_schema) {
  PlanPrompt prompt;
  prompt.system = foon_background() +
                  "\n\nTask: you plan for this robot. You get the allowed actions, the objects of the kitchen "
                  "with their attributes, and a recipe as scenes, each with the object states that must hold "
                  "at the end of that scene (what the cooking video shows). Give the sequence of actions that "
                  "reaches the targets of every scene, scene by scene in order. Add the actions the video does "
                  "not show but the targets need (an ingredient that must be cut is cut first)."
                  "\n\nThink step by step:\n"
                  "1. For the next scene, compare each target with the current state of its object.\n"
                  "2. For each difference, choose the motion whose effects make the target true.\n"
                  "3. Check that motion's requirements in the current state; if one does not hold, first add "
                  "the actions that make it hold (free a hand by placing what it holds, pick the tool, move "
                  "the ingredient where the motion needs it).\n"
                  "4. Apply each action's effects to the state before choosing the next one.\n"
                  "5. Look at the later scenes too: do not leave an object where a later scene needs a "
                  "container or a hand to be free, and do not mix or cook something a later scene needs unmixed.\n"
                  "\nConstraints:\n"
                  "- Use only the allowed motions, with exactly as many arguments as the motion has variables, "
                  "in the order the motion lists them, each argument the exact name of a hand, region or "
                  "object of the kitchen, of the kind the variable requires.\n"
                  "- A hand holds at most one thing; Pick needs an empty hand; a tool is used while held.\n"
                  "- Every requirement of an action must hold when the action runs.\n"
                  "- Number each action with the scene it works towards (scenes are numbered from 1 as listed).\n"
                  "- Answer with one JSON object that follows the reply schema, and nothing else.";

  std::ostringstream user;
  user << "Allowed actions (motion(variables) with what each requires and changes):\n"
       << describe_motions(world.library()) << "\nThe kitchen now (object attributes):\n"
       << describe_kitchen(world, world.initial_state()) << "\nRecipe \""
       << (targets.title.empty() ? targets.recipe : targets.title) << "\", targets per scene:\n"
       << describe_targets(targets) << "\n"
       << kFewShotExample << "\n\nReply schema (JSON Schema):\n"
       << reply_schema.dump(2) << "\n\nNow give the actions for the recipe above, from the kitchen as it is now.";
  prompt.user = user.str();
  return prompt;
}

}  // namespace foonkb::llm
