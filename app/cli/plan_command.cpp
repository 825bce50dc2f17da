// foonkb plan: plan a recipe's targets in a kitchen, check every step, write the plan (JSON and the
// text form beside it), print a short report, and merge the robot-level FOON into the knowledge base.
#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <optional>

#include "planner/llm/chat_client.h"
#include "planner/llm/llm_planner.h"
#include "planner/task/offline_planner.h"
#include "planner/task/robot_foon.h"
#include "planner/task/validator.h"
#include "app/cli/command.h"
#include "app/cli/command_files.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

using namespace foonkb::task;

struct PlanOptions {
  std::string environment, targets, out, library, planner = "offline";
  bool no_merge = false;
  size_t max_expansions = PlannerSettings{}.max_expansions;
  // --planner llm; the URL and model fall back to FOONKB_LLM_URL and FOONKB_LLM_MODEL, and the API
  // key comes only from FOONKB_LLM_API_KEY so that it never shows in a shell history or `ps`.
  std::string llm_url, model, transcript;
  int max_rounds = llm::LlmPlannerSettings{}.max_rounds;
  bool no_repair = false;
  double timeout_seconds = 300;
  int retries = llm::ChatSettings{}.max_retries;
};

// What any planner hands back: the plan and how it got there.
struct PlannerOutcome {
  Plan plan;
  std::string planner, model;
  size_t rounds = 0;          // re-planning rounds after failed checks
  size_t repaired = 0;        // failed checks that were repaired
  std::vector<std::string> notes;
  bool solved = true;         // false: `failure` says why, and only the transcript is written
  std::string failure;
  std::optional<nlohmann::json> transcript;  // the LLM conversation, saved beside the plan
};

// A planner as the command sees it: it gets the world and targets and returns a PlannerOutcome.
using PlannerFunction = std::function<PlannerOutcome(const World&, const Targets&)>;

std::string round_line(const llm::RoundReport& round) {
  std::string line = "round " + std::to_string(round.round) + ": " + round.verdict;
  if (round.verdict != "malformed reply") {
    line += " (" + std::to_string(round.steps_accepted) + " of " + std::to_string(round.steps_proposed) + " steps held";
    if (round.steps_ignored) line += ", " + std::to_string(round.steps_ignored) + " after the last scene dropped";
    line += ")";
  }
  for (size_t i = 0; i < round.failures.size(); ++i) line += (i ? "; " : ": ") + round.failures[i];
  return line;
}

PlannerOutcome plan_with_llm(const PlanOptions& options, const World& world, const Targets& targets) {
  llm::ChatSettings chat{options.llm_url, options.model};
  chat.fill_from_environment();
  chat.total_timeout = std::chrono::milliseconds(static_cast<long long>(options.timeout_seconds * 1000));
  chat.connect_timeout = std::min(chat.connect_timeout, chat.total_timeout);
  chat.max_retries = options.retries;
  llm::ChatClient client(chat);  // Error(Usage) when the URL or the model is missing

  llm::LlmPlannerSettings settings;
  settings.max_rounds = options.max_rounds;
  settings.repair = !options.no_repair;
  settings.offline.max_expansions = options.max_expansions;
  llm::LlmPlanner planner(client, world, targets, settings);
  llm::LlmPlanResult result;
  try {
    result = planner.plan();
  } catch (const Error& error) {
    if (error.kind() != ErrorKind::Failed) throw;
    // An HTTP error or a timeout: no plan, but the rounds until then are worth keeping.
    PlannerOutcome failed{{}, "llm", chat.model, 0, 0, {}, false, error.what(), planner.transcript()};
    return failed;
  }
  const llm::LlmPlanReport& report = result.report;

  PlannerOutcome outcome{std::move(result.plan), "llm", chat.model, 0, 0, {}, report.solved, report.failure,
                         std::move(result.transcript)};
  outcome.rounds = report.rounds > 0 ? static_cast<size_t>(report.rounds - 1) : 0;
  size_t failed_rounds = 0;
  for (const llm::RoundReport& round : report.per_round) {
    if (round.verdict != "accepted") ++failed_rounds;
    outcome.notes.push_back(round_line(round));
  }
  if (report.solved) outcome.repaired = failed_rounds;
  if (report.repaired)
    outcome.notes.push_back("repair: the offline planner added " + std::to_string(report.repaired_steps) +
                            " steps after the LLM's " + std::to_string(report.llm_steps));
  return outcome;
}

PlannerFunction make_planner(const PlanOptions& options) {
  if (options.planner == "offline") {
    return [&options](const World& world, const Targets& targets) {
      PlannerSettings settings;
      settings.max_expansions = options.max_expansions;
      PlanResult result = OfflinePlanner(world, targets, settings).plan();
      if (!result.solved())
        throw Error(ErrorKind::Failed, "no plan: " + result.reason, Location{targets.file});
      PlannerOutcome outcome{std::move(result.plan), "offline", "", 0, 0, {}};
      outcome.notes.push_back(std::to_string(result.expansions) + " states expanded");
      outcome.notes.push_back(result.status == PlanStatus::ProvenShortest ? "shortest: proven, no plan has fewer steps"
                              : "shortest: not proven (the proof search limit was reached); no plan has fewer than " +
                                    std::to_string(result.fewest_possible) + " steps");
      return outcome;
    };
  }
  if (options.planner == "llm")
    return [&options](const World& world, const Targets& targets) { return plan_with_llm(options, world, targets); };
  throw Error(ErrorKind::Usage, "unknown planner '" + options.planner + "' (use offline or llm)");
}

void run(const PlanOptions& options, const GlobalOptions& global) {
  const std::filesystem::path library_path =
      options.library.empty() ? default_motion_library_path() : std::filesystem::path(options.library);
  const MotionLibrary library = MotionLibrary::load(library_path);
  const Environment environment = Environment::load(options.environment, library);
  const Targets targets = Targets::load(options.targets, library);
  const World world(library, environment);
  PlannerOutcome outcome = make_planner(options)(world, targets);
  if (outcome.plan.recipe.empty()) outcome.plan.recipe = targets.recipe;

  const std::filesystem::path out = options.out;
  // The transcript is kept even when the planner failed: it is how one sees why.
  std::optional<std::filesystem::path> transcript_path;
  if (outcome.transcript) {
    transcript_path = options.transcript.empty() ? std::filesystem::path(out).replace_extension(".transcript.json")
                                                 : std::filesystem::path(options.transcript);
    write_text_file(*transcript_path, outcome.transcript->dump(2) + "\n");
  }
  if (!outcome.solved) {
    for (const std::string& note : outcome.notes) std::cout << note << "\n";
    if (transcript_path) std::cout << "transcript: " << transcript_path->string() << "\n";
    throw Error(ErrorKind::Failed, "no plan: " + outcome.failure, Location{targets.file});
  }

  // Whatever planned it, nothing leaves this command unchecked.
  const ValidationResult check = Validator(world).validate(outcome.plan);
  if (!check.ok()) throw Error(ErrorKind::Failed, "the planner's plan does not hold: " + feedback_text(*check.failure));

  const Recipe recipe = plan_to_recipe(world, outcome.plan, &targets,
                                       PlanProvenance{options.targets, outcome.planner, outcome.model, utc_now_iso8601()});
  std::optional<MergeReport> merged;
  if (!options.no_merge) {
    Store store = Store::open(global.database_path());
    store.transaction([&] { merged = store.merge(recipe); });
  }
  std::filesystem::path text_path = out;
  text_path.replace_extension(".txt");
  if (text_path == out) text_path += ".txt";
  write_text_file(out, plan_to_json(outcome.plan, library));
  write_text_file(text_path, plan_to_text(outcome.plan, library));

  std::cout << "plan: " << outcome.plan.steps.size() << " steps for " << targets.recipe << " (" << outcome.planner
            << (outcome.model.empty() ? "" : ", " + outcome.model) << ")\n"
            << "re-planning rounds: " << outcome.rounds << "\n"
            << "failed checks repaired: " << outcome.repaired << "\n";
  for (const std::string& note : outcome.notes) std::cout << "note: " << note << "\n";
  std::cout << "wrote: " << out.string() << ", " << text_path.string()
            << (transcript_path ? ", " + transcript_path->string() : "") << "\n";
  if (merged)
    std::cout << "merged: " << (merged->source_was_known ? "already known, nothing added" :
                                 std::to_string(merged->units_new) + " new units, " +
                                     std::to_string(merged->objects_new) + " new object nodes")
              << "\n";
}

}  // namespace

void add_plan_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* command = app.add_subcommand("plan", "Plan a recipe's targets in a kitchen, check it, write and merge it");
  command->add_option("--env", options->environment, "environment JSON (the kitchen)")->required();
  command->add_option("--targets", options->targets, "targets JSON (scenes and target object states)")->required();
  command->add_option("--out", options->out, "plan JSON to write; the text form goes beside it (.txt)")->required();
  command->add_option("--library", options->library, "motion library JSON (default data/motion_library.json)");
  command->add_option("--planner", options->planner, "offline (default) or llm");
  command->add_option("--max-expansions", options->max_expansions, "offline search limit in states");
  command->add_flag("--no-merge", options->no_merge, "do not merge the plan into the knowledge base");
  command->add_option("--llm-url", options->llm_url,
                      "llm: OpenAI-compatible base URL, e.g. http://127.0.0.1:11434/v1 (default $FOONKB_LLM_URL); "
                      "the API key is read from $FOONKB_LLM_API_KEY only");
  command->add_option("--model", options->model, "llm: model name (default $FOONKB_LLM_MODEL)");
  command->add_option("--max-rounds", options->max_rounds, "llm: LLM replies at most before the offline repair")
      ->check(CLI::Range(1, 100));
  command->add_flag("--no-repair", options->no_repair, "llm: no offline repair after the last round (the pure LLM result)");
  command->add_option("--timeout", options->timeout_seconds, "llm: seconds one request may take, generation included")
      ->check(CLI::PositiveNumber);
  command->add_option("--retries", options->retries, "llm: further attempts after HTTP 429, 5xx or a refused connection")
      ->check(CLI::Range(0, 10));
  command->add_option("--transcript", options->transcript,
                      "llm: where the transcript goes (default beside --out, .transcript.json)");
  command->callback([options, &global] { run(*options, global); });
}

}  // namespace foonkb::cli
