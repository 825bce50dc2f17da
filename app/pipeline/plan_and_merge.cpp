#include "app/pipeline/plan_and_merge.h"

#include <utility>

#include "app/pipeline/stored_plans.h"
#include "app/pipeline/work_files.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/world.h"
#include "src/model/error.h"

namespace foonkb::pipeline {

namespace {

// The targets file, or the targets a stored plan of the recipe keeps.
task::Targets request_targets(const PlanRequest& request, const std::filesystem::path& database,
                              const task::MotionLibrary& library) {
  if (request.targets.empty() == request.recipe.empty())
    throw Error(ErrorKind::Usage, "plan needs exactly one of a targets file and a stored recipe");
  if (!request.recipe.empty()) return find_stored_plan(database, request.recipe).read_targets(library);
  return task::Targets::load(request.targets, library);
}

}  // namespace

PlanReport plan_and_merge(const PlanRequest& request, const std::filesystem::path& database, Progress& progress) {
  const std::unique_ptr<task::TaskPlanner> planner = make_task_planner(request.planner, request.planner_settings);
  const task::MotionLibrary library =
      task::MotionLibrary::load(request.library.empty() ? task::default_motion_library_path() : request.library);
  const task::Environment environment = task::Environment::load(request.environment, library);
  const task::Targets targets = request_targets(request, database, library);
  const task::World world(library, environment);

  PlanReport report;
  report.recipe = targets.recipe;
  report.targets_file = targets.file;
  report.files = PlanFiles::beside(request.out);
  progress.update(std::string("planning (") + planner->name() + " planner)");
  report.outcome = planner->plan(world, targets);
  // What the kitchen did not say and the forms table did: the plan holds only if these are right.
  for (const std::string& form : environment.inferred_forms()) report.outcome.notes.push_back("form inferred: " + form);
  // The transcript is kept even when the planner failed: it is how one sees why.
  if (report.outcome.transcript) {
    report.transcript = request.transcript.empty() ? std::filesystem::path(request.out).replace_extension(".transcript.json")
                                                   : request.transcript;
    write_text_file(*report.transcript, report.outcome.transcript->dump(2) + "\n");
  }
  if (!report.outcome.solved()) return report;

  const task::PlanProvenance provenance{targets.file, report.outcome.planner, report.outcome.model,
                                        utc_now_iso8601()};
  report.merged = deliver_plan(world, targets, report.outcome.plan, provenance, report.files,
                                         request.merge ? std::optional(database) : std::nullopt)
                      .merged;
  return report;
}

}  // namespace foonkb::pipeline
