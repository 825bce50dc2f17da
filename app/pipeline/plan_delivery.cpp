#include "app/pipeline/plan_delivery.h"

#include <utility>

#include "exporters/output_file.h"
#include "planner/task/validator.h"
#include "src/model/error.h"

namespace foonkb::pipeline {

PlanFiles PlanFiles::beside(const std::filesystem::path& json) {
  std::filesystem::path text = json;
  text.replace_extension(".txt");
  if (text == json) text += ".txt";
  return {json, text};
}

DeliveredPlan deliver_plan(const task::World& world, const task::Targets& targets, task::Plan plan,
                           const task::PlanProvenance& provenance, const PlanFiles& files,
                           const std::optional<std::filesystem::path>& database,
                           const std::function<void(Source&)>& describe_source) {
  if (plan.recipe.empty()) plan.recipe = targets.recipe;
  // Whatever planned it, nothing leaves a use case unchecked.
  const task::ValidationResult check = task::Validator(world).validate(plan);
  if (!check.ok())
    throw Error(ErrorKind::Failed, "the planner's plan does not hold: " + task::feedback_text(*check.failure),
                Location{targets.file});

  DeliveredPlan delivered{task::plan_to_recipe(world, plan, &targets, provenance), std::nullopt};
  if (describe_source) describe_source(delivered.recipe.source);
  // The files first, under temporary names; then the database; then the names.
  StagedFiles staged;
  staged.write(files.json, task::plan_to_json(plan, world.library()));
  staged.write(files.text, task::plan_to_text(plan, world.library()));
  if (database) {
    Store store = Store::open(*database);
    store.transaction([&] { delivered.merged = store.merge(delivered.recipe); });
  }
  staged.commit();
  return delivered;
}

}  // namespace foonkb::pipeline
