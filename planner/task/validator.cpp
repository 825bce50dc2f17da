#include "planner/task/validator.h"

#include "src/model/text.h"

namespace foonkb::task {
namespace {

std::string kinds_text(KindMask kinds) {
  std::vector<std::string> names;
  for (int kind = 0; kind < kEntityKinds; ++kind)
    if (kinds & (1u << kind)) names.emplace_back(kind_name(static_cast<EntityKind>(kind)));
  return join(names, " or ");
}

std::string article(std::string_view word) {
  return (std::string_view("aeiou").find(word.empty() ? 'x' : word[0]) != std::string_view::npos ? "an " : "a ") +
         std::string(word);
}

// "dashi is a liquid: it cannot be grasped; pour its jug": what the hand should do instead.
std::string form_text(const World& world, const WorldState& state, EntityId object) {
  const Entity& entity = world.entities()[object];
  const std::string form(form_name(entity.form));
  std::string text = entity.name + " is " + (entity.form == PhysicalForm::Granular ? form : article(form)) +
                     ": it cannot be grasped; ";
  if (entity.form == PhysicalForm::Paste) return text + "scoop it with a tool";
  const EntityId holder = world.place(state, object);
  if (world.is_object(holder) && world.entities()[holder].kind == EntityKind::Container)
    return text + "pour its " + world.name(holder);
  return text + "it moves only in a container, poured";
}

}  // namespace

std::string_view failure_kind_name(FailureKind kind) {
  switch (kind) {
    case FailureKind::UnknownMotion: return "unknown motion";
    case FailureKind::BadArguments: return "bad arguments";
    case FailureKind::UnknownName: return "unknown name";
    case FailureKind::WrongType: return "wrong type";
    case FailureKind::SameThing: return "same thing twice";
    case FailureKind::Precondition: return "precondition";
  }
  return "";
}

std::string feedback_text(const StepFailure& failure) {
  std::string step_text = failure.motion;
  for (const auto& argument : failure.binding) step_text += " | " + argument.second;
  std::string text = "Step " + std::to_string(failure.step + 1) + " (" + step_text + ") cannot be done: ";
  if (failure.mismatches.empty()) {
    text += failure.message;
  } else {
    std::vector<std::string> parts;
    for (const Mismatch& mismatch : failure.mismatches) parts.push_back(mismatch.text);
    text += join(parts, "; and ");
  }
  text += ". The steps before it hold; give a corrected plan from step " + std::to_string(failure.step + 1) + " on.";
  return text;
}

std::variant<Action, StepFailure> Validator::resolve(const PlanStep& step, size_t index) const {
  const World& world = *world_;
  StepFailure failure{index, FailureKind::UnknownMotion, step.motion, step.arguments, {}, ""};
  const int motion_index = world.library().motion_index(step.motion);
  if (motion_index < 0) {
    std::vector<std::string> names;
    for (const Motion& motion : world.library().motions()) names.push_back(motion.name);
    failure.message = "unknown motion '" + step.motion + "'; the motions are " + join(names, ", ");
    return failure;
  }
  const Motion& motion = world.library().motions()[motion_index];
  const CompiledMotion& compiled = world.motions()[motion_index];
  failure.motion = motion.name;
  Action action;
  action.motion = static_cast<uint16_t>(motion_index);
  failure.kind = FailureKind::BadArguments;
  for (const auto& [key, value] : step.arguments)
    if (motion.variable_index(key) < 0) {
      failure.argument = key;
      failure.message = motion.name + " has no variable " + (key.empty() ? "(unnamed)" : "?" + key);
      return failure;
    }
  std::vector<std::string> missing;
  for (size_t v = 0; v < motion.variables.size(); ++v) {
    const std::string* value = step.argument(std::string_view(motion.variables[v].name).substr(1));
    if (!value) {
      missing.push_back(motion.variables[v].name.substr(1));
      continue;
    }
    auto id = world.find(*value);
    if (!id) {
      failure.kind = FailureKind::UnknownName;
      failure.argument = motion.variables[v].name.substr(1);
      failure.message = "nothing in the kitchen is named '" + *value + "' (" + motion.variables[v].name + ")" +
                        world.suggestion(*value);
      return failure;
    }
    action.binding[v] = *id;
  }
  if (!missing.empty()) {
    failure.message = motion.name + " needs " + join(missing, ", ") + " too";
    return failure;
  }
  // Types, then distinct things: each reported for every variable it concerns.
  failure.kind = FailureKind::WrongType;
  for (size_t v = 0; v < motion.variables.size(); ++v) {
    const Entity& entity = world.entities()[action.binding[v]];
    if ((compiled.kinds[v] & kind_bit(entity.kind)) == 0)
      failure.mismatches.push_back(Mismatch{entity.name, motion.variables[v].name, "type", kinds_text(compiled.kinds[v]),
                                            std::string(kind_name(entity.kind)),
                                            motion.variables[v].name + " must be " + article(kinds_text(compiled.kinds[v])) +
                                                "; " + entity.name + " is " + article(kind_name(entity.kind)),
                                            ""});
  }
  if (failure.mismatches.empty()) {
    failure.kind = FailureKind::SameThing;
    for (size_t a = 0; a < motion.variables.size(); ++a)
      for (size_t b = a + 1; b < motion.variables.size(); ++b)
        if (action.binding[a] == action.binding[b])
          failure.mismatches.push_back(Mismatch{world.name(action.binding[a]), motion.variables[b].name, "name",
                                                "not " + world.name(action.binding[a]), world.name(action.binding[a]),
                                                motion.variables[a].name + " and " + motion.variables[b].name +
                                                    " are both " + world.name(action.binding[a]) +
                                                    "; each variable needs a different thing",
                                                ""});
  }
  if (!failure.mismatches.empty()) {
    failure.message = failure.mismatches.front().text;
    return failure;
  }
  return action;
}

std::vector<Mismatch> Validator::mismatches(const WorldState& state, const Action& action) const {
  const World& world = *world_;
  const Motion& motion = world.library().motions()[action.motion];
  const CompiledMotion& compiled = world.motions()[action.motion];
  std::vector<Mismatch> result;
  if (!world.form_allows(action)) {
    const EntityId object = world.grasped(action);
    result.push_back(Mismatch{world.name(object), motion.variables[motion.manipulation.object].name, "form",
                              std::string(form_name(PhysicalForm::Solid)),
                              std::string(form_name(world.entities()[object].form)), form_text(world, state, object),
                              ""});
  }
  if (const EntityId spot = world.unreached_spot(state, action); spot != kNoEntity) {
    // The region is the hand's, the spot is not: say which hands reach it there.
    const EntityId hand = action.binding[motion.manipulation.hand];
    std::vector<std::string> spot_hands;
    for (EntityId other = 0; other < world.first_object(); ++other)
      if (world.entities()[other].kind == EntityKind::Hand && world.reaches(other, world.place(state, spot)) &&
          world.reaches_spot(state, other, spot))
        spot_hands.push_back(world.name(other));
    const std::string actual = spot_hands.empty() ? "no hand reaches it there"
                                                  : join(spot_hands, ", ") + (spot_hands.size() == 1 ? " reaches" : " reach") +
                                                        " it there";
    result.push_back(Mismatch{world.name(hand), motion.variables[motion.manipulation.hand].name, "reaches",
                              "reaches " + world.name(spot), actual,
                              world.name(hand) + " cannot reach " + world.name(spot) + " at " +
                                  world.name(world.place(state, spot)) + "; " + actual,
                              ""});
  }
  if (const EntityId enclosed = world.enclosed_in_itself(state, action); enclosed != kNoEntity) {
    result.push_back(Mismatch{world.name(enclosed), "", "place", "outside " + world.name(enclosed), "inside itself",
                              world.name(enclosed) + " would end up inside itself", ""});
  }
  if (const MotionRefusal* refusal = world.refusal(action)) {
    const std::string where = refusal->location.empty() ? "" : " with " + refusal->location;
    result.push_back(Mismatch{refusal->hand, motion.variables[motion.manipulation.hand].name, "motion",
                              "a motion for " + refusal->motion + " " + refusal->object + where, "no motion",
                              refusal->hand + " cannot " + refusal->motion + " " + refusal->object + where +
                                  " there: no motion (" + refusal->reason + ")",
                              ""});
  }
  for (size_t c = 0; c < compiled.conditions.size(); ++c) {
    const CompiledCondition& condition = compiled.conditions[c];
    if (world.condition_holds(state, action, condition)) continue;
    const Condition& source = motion.conditions[c];
    const EntityId node = action.binding[condition.variable];
    const std::string& node_name = world.name(node);
    auto operand_text = [&](const CompiledOperand& operand) -> std::string {
      if (operand.variable >= 0) return world.name(action.binding[operand.variable]);
      switch (condition.attribute) {
        case AttributeCode::Place:
        case AttributeCode::Holding:
        case AttributeCode::Contents:
        case AttributeCode::Reaches: return operand.literal == kNoEntity ? "empty" : world.name(operand.literal);
        case AttributeCode::Type: return std::string(kind_name(static_cast<EntityKind>(operand.literal)));
        case AttributeCode::Use: return world.use_name(operand.literal);
        case AttributeCode::Declared: return world.value_name(condition.declared, operand.literal);
      }
      return "";
    };
    std::vector<std::string> options;
    for (uint8_t i = 0; i < condition.operand_count; ++i) options.push_back(operand_text(condition.operands[i]));
    std::string expected = condition.op == ConditionOp::OneOf ? "one of " + join(options, ", ") : options.front();
    const bool negated = condition.op == ConditionOp::NotEquals;
    // "must not be X": the negation goes before the verb, the expected value keeps its "not".
    const std::string must_be = negated ? " must not be " : " must be ";
    if (negated) expected = "not " + expected;
    std::string actual, text;
    switch (condition.attribute) {
      case AttributeCode::Holding: {
        const EntityId held = world.holding(state, node);
        actual = held == kNoEntity ? "empty" : world.name(held);
        if (condition.op == ConditionOp::Equals && options.front() == "empty")
          text = node_name + " must be empty; it holds " + actual;
        else if (condition.op == ConditionOp::NotEquals && options.front() == "empty")
          text = node_name + " must hold something; it is empty";
        else
          text = node_name + " must hold " + expected + "; it " + (held == kNoEntity ? "is empty" : "holds " + actual);
        break;
      }
      case AttributeCode::Contents: {
        std::vector<std::string> inside;
        for (EntityId id : world.contents(state, node)) inside.push_back(world.name(id));
        actual = inside.empty() ? "empty" : join(inside, ", ");
        const std::string contains = inside.empty() ? "it is empty" : "it contains " + actual;
        if (condition.op == ConditionOp::Includes) {
          expected = "includes " + options.front();
          text = node_name + " must contain " + options.front() + "; " + contains;
        } else if (condition.op == ConditionOp::NotEquals) {
          text = node_name + " must not be empty; it is empty";
        } else {
          text = node_name + " must be empty; " + contains;
        }
        break;
      }
      case AttributeCode::Place:
        actual = world.name(world.place(state, node));
        text = node_name + " must " + (condition.op == ConditionOp::NotEquals ? "not be in " : "be in ") +
               (condition.op == ConditionOp::NotEquals ? options.front() : expected) + "; it is in " + actual;
        break;
      case AttributeCode::Reaches: {
        // The actual value is what the hand does reach, so that a planner can pick another hand.
        std::vector<std::string> reached;
        for (EntityId id = 0; id < world.entities().size(); ++id)
          if (world.entities()[id].kind == EntityKind::Region && world.reaches(node, id)) reached.push_back(world.name(id));
        actual = reached.empty() ? "no region" : join(reached, ", ");
        const std::string& target = options.front();
        const EntityId region = world.region_of(state, condition.operands[0].variable >= 0
                                                           ? action.binding[condition.operands[0].variable]
                                                           : condition.operands[0].literal);
        if (region == kNoEntity) {
          expected = "reaches " + target;
          text = node_name + " cannot reach " + target + ", which stands in no region";
        } else {
          expected = "reaches " + world.name(region);
          text = node_name + " cannot reach " + world.name(region) +
                 (region == world.find(target) ? "" : " (where " + target + " is)");
        }
        text += "; it reaches " + actual;
        break;
      }
      case AttributeCode::Type:
        actual = std::string(kind_name(world.entities()[node].kind));
        text = node_name + must_be + article(negated ? options.front() : expected) + "; it is " + article(actual);
        break;
      case AttributeCode::Use: {
        const std::string& use = world.use_name(world.entities()[node].use);
        actual = use.empty() ? "none" : use;
        text = node_name + must_be + "for " + (negated ? options.front() : expected) + "; it is for " + actual;
        break;
      }
      case AttributeCode::Declared:
        actual = world.value_name(condition.declared, world.value(state, node, condition.declared));
        text = node_name + must_be + (negated ? options.front() : expected) + "; it is " + actual;
        break;
    }
    result.push_back(Mismatch{node_name, motion.variables[condition.variable].name, source.attribute, expected, actual,
                              text, source.path});
  }
  return result;
}

std::optional<StepFailure> Validator::step(WorldState& state, const Action& action, size_t index) const {
  if (world_->holds(state, action)) {
    WorldState before = state;
    world_->apply(before, action, state);
    return std::nullopt;
  }
  PlanStep named = to_step(action);
  StepFailure failure{index, FailureKind::Precondition, named.motion, named.arguments, mismatches(state, action), ""};
  failure.message = failure.mismatches.front().text;
  return failure;
}

ValidationResult Validator::validate(const Plan& plan, WorldState start) const {
  ValidationResult result;
  WorldState next = start;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    auto resolved = resolve(plan.steps[i], i);
    if (auto* failure = std::get_if<StepFailure>(&resolved)) {
      result.failure = std::move(*failure);
      break;
    }
    const Action& action = std::get<Action>(resolved);
    if (!world_->holds(start, action)) {
      StepFailure failure{i, FailureKind::Precondition, plan.steps[i].motion, plan.steps[i].arguments,
                          mismatches(start, action), ""};
      failure.motion = world_->library().motions()[action.motion].name;
      failure.message = failure.mismatches.front().text;
      result.failure = std::move(failure);
      break;
    }
    next.values = start.values;
    world_->apply(start, action, next);
    std::swap(start, next);
    ++result.steps_checked;
  }
  result.final_state = std::move(start);
  return result;
}

PlanStep Validator::to_step(const Action& action) const {
  const Motion& motion = world_->library().motions()[action.motion];
  PlanStep step{motion.name, {}, 0, 0};
  for (size_t v = 0; v < motion.variables.size(); ++v)
    step.arguments.emplace_back(motion.variables[v].name.substr(1), world_->name(action.binding[v]));
  return step;
}

}  // namespace foonkb::task
