// Robot-level FOON: a validated plan as functional units, ready for Store::merge. Each step is one
// unit: its inputs are the object nodes its preconditions touch (the bound things, hands included,
// and the objects its effects move or change) with their states before the step, its outputs the
// same nodes after. States: an object's status ("cut"), where it is ("in[frying pan]"), a
// container's contents ("contains{beef, onion}"); a hand is "empty" or "holding[knife]".
// The source is of kind "plan"; its content hash covers the recipe name, the kitchen (kitchen_hash)
// and the plan text only, so merging the same plan for the same kitchen again adds nothing, whatever
// the time or the planner, and the same steps planned in another kitchen are a source of their own.
// Its details keep the StoredPlan (stored_plan.h): kitchen, planner, targets and steps.
#pragma once

#include <string>

#include "planner/task/plan.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"
#include "src/model/foon.h"

namespace foonkb::task {

struct PlanProvenance {
  std::string targets_file;  // the targets the plan was made for, may be empty
  std::string planner;       // "offline", "llm"
  std::string model;         // the LLM model, empty for the offline planner
  std::string time;          // when it was planned (ISO 8601), not part of the identity
};

// `plan` must hold from the world's initial state (Error(BadInput) naming the step otherwise).
// `targets` (may be null) gives the steps' scene time spans and is stored with the plan.
Recipe plan_to_recipe(const World& world, const Plan& plan, const Targets* targets, const PlanProvenance& provenance);

}  // namespace foonkb::task
