#include "planner/task/pddl.h"

#include <algorithm>
#include <sstream>

#include "planner/task/offline/compiled_targets.h"
#include "src/model/error.h"
#include "src/model/pddl_names.h"
#include "src/model/text.h"

namespace foonkb::task {
namespace {

constexpr KindMask kAnyItem = kind_bit(EntityKind::Ingredient) | kind_bit(EntityKind::Container) |
                              kind_bit(EntityKind::Tool) | kind_bit(EntityKind::Machine);

std::string type_of(KindMask kinds) {
  if (kinds == kAnyItem) return "item";
  std::vector<std::string> names;
  for (int k = 0; k < kEntityKinds; ++k)
    if (kinds & kind_bit(static_cast<EntityKind>(k))) names.emplace_back(kind_name(static_cast<EntityKind>(k)));
  if (names.size() == 1) return names.front();
  return "(either " + join(names, " ") + ")";
}

std::string any_of(const std::vector<std::string>& facts) {
  if (facts.size() == 1) return facts.front();
  return "(or " + join(facts, " ") + ")";
}

// The names of one domain and its problem: things, predicates, actions, each one-to-one.
class Vocabulary {
 public:
  explicit Vocabulary(const World& world) : world_(world) {
    for (const char* fixed : {"place", "within", "hand-reaches", "solid", "current-scene", "next-scene",
                              "wants-place", "wants-contents", "wants-inside", "reach-scene"})
      predicates_.reserve(fixed);
    for (const char* fixed : {"start", "hand", "region", "item", "ingredient", "container", "tool", "machine", "scene"})
      things_.reserve(fixed);
    actions_.reserve("reach-scene");
    for (const Entity& entity : world.entities()) entity_names_.push_back(things_.name(entity.name));
  }
  const std::string& entity(EntityId id) const { return entity_names_[id]; }
  const std::string& thing(const std::string& label) { return things_.name(label); }
  // Composite names join their parts' names with '-': use-mix_in, status-cut, wants-status-cut.
  const std::string& use(const std::string& use) { return predicate({"use", use}); }
  const std::string& value(size_t attribute, size_t value) {
    const AttributeSpec& spec = world_.library().attributes()[attribute];
    return predicate({spec.name, spec.values[value]});
  }
  const std::string& wants(size_t attribute, size_t value) {
    const AttributeSpec& spec = world_.library().attributes()[attribute];
    return predicate({"wants", spec.name, spec.values[value]});
  }
  const std::string& kind(EntityKind kind) { return predicate({"kind", std::string(kind_name(kind))}); }
  const std::string& action(const std::string& motion) { return actions_.name(motion); }

 private:
  const std::string& predicate(const std::vector<std::string>& parts) {
    std::vector<std::string> names;
    for (const std::string& part : parts) names.push_back(pddl_symbol(part));
    return predicates_.name(join(parts, "\n"), join(names, "-"));
  }

  const World& world_;
  PddlNames things_{"thing"}, predicates_{"p"}, actions_{"motion"};
  std::vector<std::string> entity_names_;
};

// One motion as a PDDL action; records the constants (entity literals) and kinds it names.
class ActionWriter {
 public:
  ActionWriter(const World& world, Vocabulary& names, std::vector<EntityId>& constants, std::vector<bool>& kinds_used)
      : world_(world), names_(names), constants_(constants), kinds_used_(kinds_used) {}

  std::string write(size_t index) {
    const Motion& motion = world_.library().motions()[index];
    const CompiledMotion& compiled = world_.motions()[index];
    motion_ = &motion;
    std::ostringstream out;
    out << "  (:action " << names_.action(motion.name) << "\n";
    if (!motion.description.empty()) out << "    ; " << motion.description << "\n";
    out << "    :parameters (";
    for (size_t v = 0; v < motion.variables.size(); ++v)
      out << (v ? " " : "") << variable(v) << " - " << type_of(compiled.kinds[v]);
    out << ")\n    :precondition (and";
    for (size_t a = 0; a < motion.variables.size(); ++a)
      for (size_t b = a + 1; b < motion.variables.size(); ++b)
        if (compiled.kinds[a] & compiled.kinds[b]) out << "\n      (not (= " << variable(a) << " " << variable(b) << "))";
    if (motion.manipulation.kind == ManipulationKind::Grasp) out << "\n      (solid " << variable(motion.manipulation.object) << ")";
    for (size_t c = 0; c < compiled.conditions.size(); ++c)
      out << "\n      " << condition(compiled.conditions[c], motion.conditions[c]);
    out << ")\n    :effect (and";
    for (const CompiledEffect& effect : compiled.effects) out << effect_text(effect);
    out << "))\n";
    return out.str();
  }

 private:
  std::string variable(size_t v) const {
    std::string name(1, '?');
    name.append(pddl_symbol(motion_->variables[v].name, "v"));
    return name;
  }

  std::string operand(const CompiledOperand& item) {
    if (item.variable >= 0) return variable(static_cast<size_t>(item.variable));
    if (std::find(constants_.begin(), constants_.end(), item.literal) == constants_.end()) constants_.push_back(item.literal);
    return names_.entity(item.literal);
  }

  static std::string negated(const std::string& fact) { return "(not " + fact + ")"; }
  static std::string holds_something(const std::string& holder) {
    return "(exists (?inside - object) (place ?inside " + holder + "))";
  }

  // The fact that one operand of a condition on `node` states.
  std::string fact(const CompiledCondition& condition, const std::string& node, const CompiledOperand& item,
                   const Condition& source) {
    switch (condition.attribute) {
      case AttributeCode::Place:
        if (item.variable < 0 && item.literal == kNoEntity) unsupported(source, "a place cannot be empty");
        return "(place " + node + " " + operand(item) + ")";
      case AttributeCode::Holding:
      case AttributeCode::Contents:
        // Equals "empty" is negated by the caller's op: the fact is "holds something".
        if (item.variable < 0 && item.literal == kNoEntity) return holds_something(node);
        return "(place " + operand(item) + " " + node + ")";
      case AttributeCode::Reaches:
        return "(exists (?region - region) (and (hand-reaches " + node + " ?region) (within " + operand(item) +
               " ?region)))";
      case AttributeCode::Use:
        if (item.variable >= 0) unsupported(source, "a use must be a value");
        return "(" + names_.use(world_.use_name(item.literal)) + " " + node + ")";
      case AttributeCode::Type:
        if (item.variable >= 0) unsupported(source, "a type must be a value");
        kinds_used_[item.literal] = true;
        return "(" + names_.kind(static_cast<EntityKind>(item.literal)) + " " + node + ")";
      case AttributeCode::Declared:
        if (item.variable >= 0) unsupported(source, "a " + source.attribute + " must be a value");
        return "(" + names_.value(condition.declared, item.literal) + " " + node + ")";
    }
    return {};
  }

  std::string condition(const CompiledCondition& condition, const Condition& source) {
    const std::string node = variable(condition.variable);
    std::vector<std::string> facts;
    for (uint8_t i = 0; i < condition.operand_count; ++i) facts.push_back(fact(condition, node, condition.operands[i], source));
    const bool empty_literal = condition.operand_count == 1 && condition.operands[0].variable < 0 &&
                               condition.operands[0].literal == kNoEntity &&
                               (condition.attribute == AttributeCode::Holding || condition.attribute == AttributeCode::Contents);
    switch (condition.op) {
      case ConditionOp::Equals: return empty_literal ? negated(facts.front()) : facts.front();
      case ConditionOp::NotEquals: return empty_literal ? facts.front() : negated(facts.front());
      case ConditionOp::OneOf: return any_of(facts);
      case ConditionOp::Includes: return facts.front();
    }
    return {};
  }

  // The facts that make a declared attribute `value` and no other value.
  std::string set_value(uint8_t attribute, uint16_t value, const std::string& node) {
    std::string text;
    const size_t count = world_.library().attributes()[attribute].values.size();
    for (size_t v = 0; v < count; ++v) {
      const std::string fact = "(" + names_.value(attribute, v) + " " + node + ")";
      text += (text.empty() ? "" : " ") + (v == value ? fact : negated(fact));
    }
    return text;
  }

  std::string effect_text(const CompiledEffect& effect) {
    const std::string node = variable(effect.variable);
    if (effect.attribute == AttributeCode::Declared && effect.value.variable >= 0)
      throw Error(ErrorKind::BadInput, "PDDL: a declared attribute is set to a value, not a variable",
                  Location{world_.library().file()});
    if (effect.on_contents) {
      const std::string change = effect.attribute == AttributeCode::Place
                                     ? "(not (place ?inside " + node + ")) (place ?inside " + operand(effect.value) + ")"
                                     : set_value(effect.declared, effect.value.literal, "?inside");
      return "\n      (forall (?inside - object) (when (place ?inside " + node + ") (and " + change + ")))";
    }
    if (effect.attribute == AttributeCode::Place)
      return "\n      (forall (?old - object) (when (place " + node + " ?old) (not (place " + node + " ?old))))"
             "\n      (place " + node + " " + operand(effect.value) + ")";
    return "\n      " + set_value(effect.declared, effect.value.literal, node);
  }

  [[noreturn]] void unsupported(const Condition& source, const std::string& what) const {
    throw Error(ErrorKind::BadInput, "PDDL: " + what, Location{world_.library().file(), 0, source.path});
  }

  const World& world_;
  Vocabulary& names_;
  std::vector<EntityId>& constants_;
  std::vector<bool>& kinds_used_;
  const Motion* motion_ = nullptr;
};

std::string reach_scene_action(const World& world, Vocabulary& names) {
  std::ostringstream out;
  out << "  (:action reach-scene\n"
         "    ; the targets of scene ?next hold: the plan has come to the end of that scene\n"
         "    :parameters (?done - scene ?next - scene)\n"
         "    :precondition (and (current-scene ?done) (next-scene ?done ?next)\n"
         "      (forall (?thing - object ?where - object) (imply (wants-place ?next ?thing ?where) (place ?thing ?where)))\n"
         "      (forall (?holder - object ?thing - object) (imply (wants-contents ?next ?holder)\n"
         "        (and (imply (place ?thing ?holder) (wants-inside ?next ?holder ?thing))\n"
         "             (imply (wants-inside ?next ?holder ?thing) (place ?thing ?holder)))))";
  const auto& attributes = world.library().attributes();
  for (size_t a = 0; a < attributes.size(); ++a)
    for (size_t v = 0; v < attributes[a].values.size(); ++v)
      out << "\n      (forall (?thing - object) (imply (" << names.wants(a, v) << " ?next ?thing) (" << names.value(a, v)
          << " ?thing)))";
  out << ")\n    :effect (and (not (current-scene ?done)) (current-scene ?next)))\n";
  return out.str();
}

std::string problem_name(const Targets& targets) {
  return pddl_symbol(targets.recipe.empty() ? std::string("kitchen") : targets.recipe, "recipe");
}

}  // namespace

PddlTask robot_pddl(const World& world, const Targets& targets) {
  Vocabulary names(world);
  std::vector<EntityId> constants;
  std::vector<bool> kinds_used(kEntityKinds, false);
  const MotionLibrary& library = world.library();
  const auto& attributes = library.attributes();

  std::string actions;
  ActionWriter writer(world, names, constants, kinds_used);
  for (size_t m = 0; m < library.motions().size(); ++m) actions += writer.write(m);
  actions += reach_scene_action(world, names);

  // The uses any kitchen object has or any condition names.
  std::vector<std::string> uses;
  auto add_use = [&](const std::string& use) {
    if (!use.empty() && std::find(uses.begin(), uses.end(), use) == uses.end()) uses.push_back(use);
  };
  for (const Entity& entity : world.entities()) add_use(world.use_name(entity.use));
  for (const CompiledMotion& motion : world.motions())
    for (const CompiledCondition& condition : motion.conditions)
      if (condition.attribute == AttributeCode::Use)
        for (uint8_t i = 0; i < condition.operand_count; ++i)
          if (condition.operands[i].variable < 0) add_use(world.use_name(condition.operands[i].literal));

  std::ostringstream domain;
  domain << "; The robot's motions (" << library.file() << ") for the PDDL planners; foonkb writes it.\n"
         << "(define (domain foonkb-robot)\n"
         << "  (:requirements :adl :derived-predicates)\n"
         << "  (:types hand region item scene - object\n"
         << "          ingredient container tool machine - item)\n";
  if (!constants.empty()) {
    domain << "  (:constants";
    for (EntityId id : constants) domain << " " << names.entity(id) << " - " << kind_name(world.entities()[id].kind);
    domain << ")\n";
  }
  domain << "  (:predicates\n"
         << "    (place ?thing - object ?where - object)      ; in a hand, on a region, in a container or machine\n"
         << "    (within ?thing - object ?region - region)    ; derived: the region it stands in, through its holders\n"
         << "    (hand-reaches ?hand - hand ?region - region)\n"
         << "    (solid ?thing - object)                      ; a hand grasps only solids\n";
  for (const std::string& use : uses) domain << "    (" << names.use(use) << " ?thing - object)\n";
  for (int k = 0; k < kEntityKinds; ++k)
    if (kinds_used[k]) domain << "    (" << names.kind(static_cast<EntityKind>(k)) << " ?thing - object)\n";
  for (size_t a = 0; a < attributes.size(); ++a)
    for (size_t v = 0; v < attributes[a].values.size(); ++v) domain << "    (" << names.value(a, v) << " ?thing - object)\n";
  domain << "    (current-scene ?scene - scene)\n"
         << "    (next-scene ?done - scene ?next - scene)\n"
         << "    (wants-place ?scene - scene ?thing - object ?where - object)\n"
         << "    (wants-contents ?scene - scene ?holder - object)  ; exactly its wants-inside things, none for empty\n"
         << "    (wants-inside ?scene - scene ?holder - object ?thing - object)\n";
  for (size_t a = 0; a < attributes.size(); ++a)
    for (size_t v = 0; v < attributes[a].values.size(); ++v)
      domain << "    (" << names.wants(a, v) << " ?scene - scene ?thing - object)\n";
  domain << "  )\n"
         << "  (:derived (within ?thing - object ?region - region)\n"
         << "    (or (= ?thing ?region) (exists (?holder - object) (and (place ?thing ?holder) (within ?holder ?region)))))\n"
         << actions << ")\n";

  // The problem: the kitchen's things, its initial state, the scenes and what each wants.
  std::vector<std::string> scene_names{"start"};
  std::vector<std::vector<offline::Check>> scene_checks;
  for (size_t s = 0; s < targets.scenes.size(); ++s) {
    if (!targets.scenes[s].relevant || targets.scenes[s].targets.empty()) continue;
    scene_checks.push_back(offline::scene_checks(world, targets, s));
    scene_names.push_back(names.thing("scene " + std::to_string(s + 1)));
  }
  std::ostringstream problem;
  problem << "; " << (targets.title.empty() ? targets.recipe : targets.title) << " in " << world.environment().file
          << " with the targets of " << targets.file << "; foonkb writes it.\n"
          << "(define (problem " << problem_name(targets) << ")\n"
          << "  (:domain foonkb-robot)\n"
          << "  (:objects";
  for (EntityId id = 0; id < world.entities().size(); ++id)
    if (std::find(constants.begin(), constants.end(), id) == constants.end())
      problem << "\n    " << names.entity(id) << " - " << kind_name(world.entities()[id].kind);
  problem << "\n    " << join(scene_names, " ") << " - scene)\n  (:init";
  const WorldState initial = world.initial_state();
  for (EntityId id = world.first_object(); id < world.entities().size(); ++id) {
    const Entity& entity = world.entities()[id];
    const std::string& name = names.entity(id);
    problem << "\n    (place " << name << " " << names.entity(world.place(initial, id)) << ")";
    for (size_t a = 0; a < attributes.size(); ++a) problem << " (" << names.value(a, world.value(initial, id, a)) << " " << name << ")";
    if (entity.form == PhysicalForm::Solid) problem << " (solid " << name << ")";
    if (entity.use) problem << " (" << names.use(world.use_name(entity.use)) << " " << name << ")";
  }
  for (EntityId id = 0; id < world.entities().size(); ++id)
    if (kinds_used[static_cast<int>(world.entities()[id].kind)])
      problem << "\n    (" << names.kind(world.entities()[id].kind) << " " << names.entity(id) << ")";
  for (EntityId hand = 0; hand < world.entities().size(); ++hand) {
    if (world.entities()[hand].kind != EntityKind::Hand) continue;
    problem << "\n   ";
    for (EntityId region = 0; region < world.entities().size(); ++region)
      if (world.entities()[region].kind == EntityKind::Region && world.reaches(hand, region))
        problem << " (hand-reaches " << names.entity(hand) << " " << names.entity(region) << ")";
  }
  problem << "\n    (current-scene start)";
  for (size_t s = 1; s < scene_names.size(); ++s) {
    const std::string& scene = scene_names[s];
    problem << "\n    (next-scene " << scene_names[s - 1] << " " << scene << ")";
    for (const offline::Check& check : scene_checks[s - 1]) {
      const std::string& thing = names.entity(check.entity);
      problem << "\n     ";
      switch (check.attribute) {
        case AttributeCode::Place: problem << " (wants-place " << scene << " " << thing << " " << names.entity(check.value) << ")"; break;
        case AttributeCode::Holding:
          if (check.value == kNoEntity) problem << " (wants-contents " << scene << " " << thing << ")";
          else problem << " (wants-place " << scene << " " << names.entity(check.value) << " " << thing << ")";
          break;
        case AttributeCode::Contents:
          problem << " (wants-contents " << scene << " " << thing << ")";
          for (EntityId member : check.members) problem << " (wants-inside " << scene << " " << thing << " " << names.entity(member) << ")";
          break;
        default: problem << " (" << names.wants(check.declared, check.value) << " " << scene << " " << thing << ")"; break;
      }
      problem << "  ; " << check.text;
    }
  }
  // On a line of its own: the last line may end in a comment.
  problem << "\n  )\n  (:goal (current-scene " << scene_names.back() << "))\n)\n";
  return {domain.str(), problem.str()};
}

}  // namespace foonkb::task
