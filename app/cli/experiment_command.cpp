// foonkb experiment: the paper's comparison (app/pipeline/experiment.h). Every recipe of a folder
// planned by the few-shot LLM alone, by the LLM with FOON validation and feedback, and by the
// offline planner; the table as Markdown and JSON with every transcript in the output folder, the
// totals printed. The knowledge base is not touched.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/terminal_progress.h"
#include "app/pipeline/experiment.h"

namespace foonkb::cli {
namespace {

struct ExperimentOptions {
  pipeline::ExperimentRequest request;
  // The URL and model fall back to FOONKB_LLM_URL and FOONKB_LLM_MODEL; the API key comes only
  // from FOONKB_LLM_API_KEY.
  double timeout_seconds = 300;
  std::string llm_mode = "recipe";
};

void run(const ExperimentOptions& options) {
  pipeline::ExperimentRequest request = options.request;
  request.per_scene = options.llm_mode == "scene";
  llm::ChatSettings& chat = request.chat;
  chat.fill_from_environment();
  chat.total_timeout = std::chrono::milliseconds(static_cast<long long>(options.timeout_seconds * 1000));
  chat.connect_timeout = std::min(chat.connect_timeout, chat.total_timeout);

  TerminalProgress progress;
  const pipeline::ExperimentReport report = pipeline::run_experiment(request, progress);
  for (const pipeline::PlannerTotals& total : report.totals) {
    std::cout << total.planner << ": " << total.complete << " of " << total.runs << " complete valid plans";
    if (total.complete && total.planner != "offline")
      std::cout << ", " << std::fixed << std::setprecision(2) << total.mean_rounds_complete << " rounds on average";
    for (size_t i = 0; i < total.causes.size(); ++i)
      std::cout << (i ? ", " : "; failed rounds: ") << total.causes[i].first << " " << total.causes[i].second;
    std::cout << "\n";
  }
  std::cout << "wrote: " << report.markdown.string() << ", " << report.json.string() << ", "
            << (request.out / "transcripts").string() << "/\n";
}

}  // namespace

void add_experiment_command(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<ExperimentOptions>();
  pipeline::ExperimentRequest& request = options->request;
  CLI::App* command = app.add_subcommand("experiment", helper_summary("experiment"));
  command->add_option("--env", request.environment, "environment JSON (the kitchen)")->required();
  command->add_option("--recipes", request.recipes, "folder of <recipe>/targets.json (e.g. data/recipes)")->required();
  command->add_option("--out", request.out, "output folder: results.md, results.json, transcripts/")->required();
  command->add_option("--llm-url", request.chat.base_url,
                      "OpenAI-compatible base URL, e.g. http://127.0.0.1:8080/v1 (default $FOONKB_LLM_URL); "
                      "the API key is read from $FOONKB_LLM_API_KEY only");
  command->add_option("--model", request.chat.model, "model name (default $FOONKB_LLM_MODEL)");
  command->add_option("--runs", request.runs, "runs per recipe of each LLM planner (default 1)")->check(CLI::Range(1, 1000));
  command->add_option("--max-rounds", request.max_rounds, "llm-foon: LLM replies at most (default 5)")
      ->check(CLI::Range(1, 100));
  command->add_option("--temperature", request.chat.temperature, "sampling temperature (default 0); run r sends seed r-1")
      ->check(CLI::Range(0.0, 2.0));
  command->add_option("--timeout", options->timeout_seconds, "seconds one request may take, generation included")
      ->check(CLI::PositiveNumber);
  command->add_option("--retries", request.chat.max_retries, "further attempts after HTTP 429, 5xx or a refused connection")
      ->check(CLI::Range(0, 10));
  add_llm_mode_option(*command, options->llm_mode);
  command->add_option("--library", request.library, "motion library JSON (default data/motion_library.json)");
  command->add_option("--max-expansions", request.offline.max_expansions, "offline search limit in states");
  command->callback([options] { run(*options); });
}

}  // namespace foonkb::cli
