// Validator: the FOON check of a plan against a kitchen. A step is instantiated from the library
// (its arguments bound to the motion's variables and type-checked), every input node is compared
// with the current state, and either the outputs are applied (the next state) or a StepFailure
// says why not: step, motion, binding and, per mismatched attribute, the expected and the actual
// value ("Right hand must be empty; it holds knife"). A grasp of a non-solid is a mismatch of the
// attribute "form" ("dashi is a liquid: it cannot be grasped; pour its jug"). Names the kitchen or
// library lack are failures of their own kind, never a crash. feedback_text() renders a failure for an LLM.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "planner/task/plan.h"
#include "planner/task/world.h"

namespace foonkb::task {

enum class FailureKind {
  UnknownMotion,  // the library has no such motion
  BadArguments,   // a variable is missing, or an argument names no variable of the motion
  UnknownName,    // an argument names nothing in the kitchen
  WrongType,      // an argument is of the wrong kind (onion as ?tool)
  SameThing,      // two variables bound to one thing
  Precondition,   // an input node does not match the state
};
std::string_view failure_kind_name(FailureKind kind);  // "unknown motion", ...

struct Mismatch {
  std::string node;       // the bound thing, e.g. "Right hand"
  std::string variable;   // "?hand"
  std::string attribute;  // "holding"
  std::string expected, actual;
  std::string text;       // "Right hand must be empty; it holds knife"
  std::string condition;  // JSON path of the condition in the library; empty for the built-in form check
};

struct StepFailure {
  size_t step = 0;  // 0-based
  FailureKind kind = FailureKind::Precondition;
  std::string motion;
  std::vector<std::pair<std::string, std::string>> binding;  // as given: variable (no '?'), value
  std::vector<Mismatch> mismatches;  // every mismatch of the step (Precondition, WrongType, SameThing)
  std::string message;               // one line summary
  std::string argument;  // UnknownName, BadArguments: the argument at fault (variable, no '?'), if one
};

// "Step 4 (Pick | knife | Right hand | Right storage) cannot be done: Right hand must be empty; it
// holds knife." plus how to go on.
std::string feedback_text(const StepFailure& failure);

struct ValidationResult {
  bool ok() const { return !failure; }
  size_t steps_checked = 0;  // steps that held
  std::optional<StepFailure> failure;
  WorldState final_state;  // after the last step that held
};

class Validator {
 public:
  explicit Validator(const World& world) : world_(&world) {}
  const World& world() const { return *world_; }

  // Binds a named step; an Action, or the failure of the step's own kind.
  std::variant<Action, StepFailure> resolve(const PlanStep& step, size_t index) const;
  // Checks a resolved action in `state`: on success applies it and returns nothing.
  std::optional<StepFailure> step(WorldState& state, const Action& action, size_t index) const;
  // Every mismatch of a resolved action in `state` (empty when it holds).
  std::vector<Mismatch> mismatches(const WorldState& state, const Action& action) const;
  ValidationResult validate(const Plan& plan) const { return validate(plan, world_->initial_state()); }
  ValidationResult validate(const Plan& plan, WorldState start) const;

  // The named step of an action, for plans the planners make.
  PlanStep to_step(const Action& action) const;

 private:
  const World* world_;
};

}  // namespace foonkb::task
