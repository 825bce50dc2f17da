// foonkb validate: check a plan (JSON or text form) against a kitchen; exit 0 only if every step
// holds, else print every mismatch of the first failing step and exit 2.
#include <iostream>

#include "planner/task/validator.h"
#include "app/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {
namespace {

using namespace foonkb::task;

struct ValidateOptions {
  std::string environment, plan, library;
};

void run(const ValidateOptions& options) {
  const std::filesystem::path library_path =
      options.library.empty() ? default_motion_library_path() : std::filesystem::path(options.library);
  const MotionLibrary library = MotionLibrary::load(library_path);
  const Environment environment = Environment::load(options.environment, library);
  const Plan plan = read_plan(options.plan, library);
  const World world(library, environment);
  const ValidationResult result = Validator(world).validate(plan);
  if (result.ok()) {
    std::cout << "plan holds: " << result.steps_checked << " steps\n";
    return;
  }
  const StepFailure& failure = *result.failure;
  std::cout << "step " << failure.step + 1 << " fails (" << failure_kind_name(failure.kind) << "): " << failure.motion;
  for (const auto& argument : failure.binding) std::cout << " | " << argument.second;
  std::cout << "\n";
  if (failure.mismatches.empty()) std::cout << "  " << failure.message << "\n";
  for (const Mismatch& mismatch : failure.mismatches)
    std::cout << "  " << mismatch.text << " [" << mismatch.variable << " " << mismatch.attribute << ": expected "
              << mismatch.expected << ", actual " << mismatch.actual << "]\n";
  // A text plan is named by line, a JSON plan by the JSON path of the step (and its argument).
  const int line = plan.steps[failure.step].line;
  const std::string path = line > 0 ? "" : "/steps/" + std::to_string(failure.step) +
                                               (failure.argument.empty() ? "" : "/" + failure.argument);
  throw Error(ErrorKind::BadInput, "the plan does not hold: " + failure.message, Location{options.plan, line, path});
}

}  // namespace

void add_validate_command(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = app.add_subcommand("validate", "Check a plan against a kitchen; exit 0 only if every step holds");
  command->add_option("--env", options->environment, "environment JSON (the kitchen)")->required();
  command->add_option("--plan", options->plan, "plan, JSON or the text form")->required();
  command->add_option("--library", options->library, "motion library JSON (default data/motion_library.json)");
  command->callback([options] { run(*options); });
}

}  // namespace foonkb::cli
