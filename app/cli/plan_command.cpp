// foonkb plan: plan a recipe's targets (a file, or a stored recipe's) in a kitchen, check every step,
// write the plan (JSON and the text form beside it), print a short report, and merge the robot-level
// FOON into the knowledge base.
#include <algorithm>
#include <chrono>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/command_line.h"
#include "app/cli/terminal_progress.h"
#include "app/pipeline/plan_and_merge.h"
#include "planner/llm/chat_client.h"
#include "src/model/error.h"

namespace foonkb::cli {
namespace {

struct PlanOptions {
  pipeline::PlanRequest request;
  // --planner llm; the URL and model fall back to FOONKB_LLM_URL and FOONKB_LLM_MODEL, and the API
  // key comes only from FOONKB_LLM_API_KEY so that it never shows in a shell history or `ps`.
  double timeout_seconds = 300;
  bool no_merge = false, no_repair = false;
  std::string llm_mode = "recipe";
};

void run(const PlanOptions& options, const GlobalOptions& global) {
  pipeline::PlanRequest request = options.request;
  if (request.targets.empty() && request.recipe.empty())
    throw Error(ErrorKind::Usage, "plan: --targets FILE or --recipe NAME is required");
  request.merge = !options.no_merge;
  request.planner_settings.repair = !options.no_repair;
  request.planner_settings.per_scene = options.llm_mode == "scene";
  llm::ChatSettings& chat = request.planner_settings.chat;
  chat.fill_from_environment();
  chat.total_timeout = std::chrono::milliseconds(static_cast<long long>(options.timeout_seconds * 1000));
  chat.connect_timeout = std::min(chat.connect_timeout, chat.total_timeout);

  TerminalProgress progress;
  const pipeline::PlanReport report = pipeline::plan_and_merge(request, global.database_path(), progress);
  const task::PlannerOutcome& outcome = report.outcome;
  if (!outcome.solved()) {
    for (const std::string& note : outcome.notes) std::cout << note << "\n";
    if (report.transcript) std::cout << "transcript: " << report.transcript->string() << "\n";
    throw Error(ErrorKind::Failed, "no plan: " + outcome.failure, Location{report.targets_file});
  }

  std::cout << "plan: " << outcome.plan.steps.size() << " steps for " << report.recipe << " (" << outcome.planner
            << (outcome.model.empty() ? "" : ", " + outcome.model) << ")\n"
            << "re-planning rounds: " << outcome.rounds << "\n"
            << "failed checks repaired: " << outcome.repaired << "\n";
  for (const std::string& note : outcome.notes) std::cout << "note: " << note << "\n";
  std::cout << "wrote: " << report.files.json.string() << ", " << report.files.text.string()
            << (report.transcript ? ", " + report.transcript->string() : "") << "\n";
  if (report.merged) std::cout << merged_line(*report.merged) << "\n";
}

}  // namespace

void add_plan_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<PlanOptions>();
  pipeline::PlanRequest& request = options->request;
  pipeline::TaskPlannerSettings& planner = request.planner_settings;
  CLI::App* command = app.add_subcommand("plan", helper_summary("plan"));
  command->add_option("--env", request.environment, "environment JSON (the kitchen)")->required();
  CLI::Option* targets =
      command->add_option("--targets", request.targets, "targets JSON (scenes and target object states)");
  CLI::Option* recipe = command->add_option(
      "--recipe", request.recipe, "a stored recipe (planned or ingested, see foonkb plans) to re-plan in --env");
  targets->excludes(recipe);
  command->add_option("--out", request.out, "plan JSON to write; the text form goes beside it (.txt)")->required();
  command->add_option("--library", request.library, "motion library JSON (default data/motion_library.json)");
  command->add_option("--planner", request.planner, "offline (default) or llm");
  command->add_option("--max-expansions", planner.offline.max_expansions, "offline search limit in states");
  command->add_flag("--no-merge", options->no_merge, "do not merge the plan into the knowledge base");
  command->add_option("--llm-url", planner.chat.base_url,
                      "llm: OpenAI-compatible base URL, e.g. http://127.0.0.1:11434/v1 (default $FOONKB_LLM_URL); "
                      "the API key is read from $FOONKB_LLM_API_KEY only");
  command->add_option("--model", planner.chat.model, "llm: model name (default $FOONKB_LLM_MODEL)");
  command->add_option("--max-rounds", planner.max_rounds, "llm: LLM replies at most before the offline repair")
      ->check(CLI::Range(1, 100));
  command->add_flag("--no-repair", options->no_repair, "llm: no offline repair after the last round (the pure LLM result)");
  add_llm_mode_option(*command, options->llm_mode);
  command->add_option("--timeout", options->timeout_seconds, "llm: seconds one request may take, generation included")
      ->check(CLI::PositiveNumber);
  command->add_option("--retries", planner.chat.max_retries,
                      "llm: further attempts after HTTP 429, 5xx or a refused connection")
      ->check(CLI::Range(0, 10));
  command->add_option("--transcript", request.transcript,
                      "llm: where the transcript goes (default beside --out, .transcript.json)");
  command->callback([options, &global] { run(*options, global); });
}

}  // namespace foonkb::cli
