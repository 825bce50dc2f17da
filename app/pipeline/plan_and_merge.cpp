#include "app/pipeline/plan_and_merge.h"

#include <utility>

#include "app/pipeline/work_files.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/world.h"

namespace foonkb::pipeline {

PlanReport plan_and_merge(const PlanRequest& request, const std::filesystem::path& database, Progress& progress) {
  const std::unique_ptr<task::TaskPlanner> planner = make_task_planner(request.planner, request.planner_settings);
  const task::MotionLibrary library =
      task::MotionLibrary::load(request.library.empty() ? task::default_motion_library_path() : request.library);
  const task::Environment environment = task::Environment::load(request.environment, library);
  const task::Targets targets = task::Targets::load(request.targets, library);
  const task::World world(library, environment);

  PlanReport report;
  report.recipe = targets.recipe;
  report.targets_file = targets.file;
  report.files = PlanFiles::beside(request.out);
  progress.update(std::string("planning (") + planner->name() + " planner)");
  report.outcome = planner->plan(world, targets);
  // The transcript is kept even when the planner failed: it is how one sees why.
  if (report.outcome.transcript) {
    report.transcript = request.transcript.empty() ? std::filesystem::path(request.out).replace_extension(".transcript.json")
                                                   : request.transcript;
    write_text_file(*report.transcript, report.outcome.transcript->dump(2) + "\n");
  }
  if (!report.outcome.solved()) return report;

  const task::PlanProvenance provenance{request.targets.string(), report.outcome.planner, report.outcome.model,
                                        utc_now_iso8601()};
  report.merged = deliver_plan(world, targets, report.outcome.plan, provenance, report.files,
                                         request.merge ? std::optional(database) : std::nullopt)
                      .merged;
  return report;
}

}  // namespace foonkb::pipeline
