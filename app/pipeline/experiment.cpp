#include "app/pipeline/experiment.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <utility>

#include "app/pipeline/work_files.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"
#include "src/model/error.h"
#include "src/model/text.h"

namespace foonkb::pipeline {

using nlohmann::json;

namespace {

const std::string kLlmOnly = "llm-only", kLlmFoon = "llm-foon", kOffline = "offline";

struct Recipe {
  std::string name;
  task::Targets targets;
};

// Every <folder>/<name>/targets.json, by name.
std::vector<Recipe> load_recipes(const std::filesystem::path& folder, const task::MotionLibrary& library) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw Error(ErrorKind::NotFound, "no recipe folder", Location{folder.string()});
  std::vector<Recipe> recipes;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::filesystem::path file = entry.path() / "targets.json";
    if (entry.is_directory() && std::filesystem::is_regular_file(file))
      recipes.push_back({entry.path().filename().string(), task::Targets::load(file, library)});
  }
  if (recipes.empty())
    throw Error(ErrorKind::NotFound, "no <recipe>/targets.json in the recipe folder", Location{folder.string()});
  std::sort(recipes.begin(), recipes.end(), [](const Recipe& a, const Recipe& b) { return a.name < b.name; });
  return recipes;
}

std::string percent(size_t part, size_t whole) {
  char text[16];
  std::snprintf(text, sizeof text, "%.0f%%", whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
  return text;
}

std::string two_decimals(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

// A table cell: no line breaks, no column separators.
std::string table_cell(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '|') escaped += "\\|";
    else if (c == '\n') escaped += ' ';
    else escaped += c;
  }
  return escaped;
}

std::string causes_text(const std::vector<FailureCause>& causes) {
  std::string text;
  for (const FailureCause& cause : causes) {
    if (!text.empty()) text += "; ";
    if (cause.round > 0) text += "round " + std::to_string(cause.round) + " ";
    text += cause.kind + (cause.detail.empty() ? "" : ": " + cause.detail);
  }
  return text;
}

class ExperimentRunner {
 public:
  ExperimentRunner(const ExperimentRequest& request, const task::World& world, Progress& progress)
      : request_(&request), world_(&world), progress_(&progress) {}

  // One LLM run: max_rounds replies at most, never repaired. The transcript is written also when
  // the endpoint fails, before the error goes on.
  ExperimentRun llm_run(const Recipe& recipe, const std::string& planner, int run, int max_rounds) {
    llm::ChatSettings chat = request_->chat;
    chat.seed = request_->chat.seed + run - 1;
    llm::ChatClient client(chat);
    llm::LlmPlannerSettings settings;
    settings.max_rounds = max_rounds;
    settings.repair = false;
    settings.per_scene = request_->per_scene;
    settings.offline = request_->offline;
    llm::LlmPlanner llm_planner(client, *world_, recipe.targets, settings);

    ExperimentRun result;
    result.run = run;
    result.transcript = std::filesystem::path("transcripts") /
                        (recipe.name + "-" + planner + "-" + std::to_string(run) + ".json");
    const std::filesystem::path transcript_file = request_->out / *result.transcript;
    llm::LlmPlanResult planned;
    try {
      planned = llm_planner.plan();
    } catch (const Error& error) {
      if (error.kind() == ErrorKind::Failed)
        write_text_file(transcript_file, llm_planner.transcript().dump(2) + "\n");
      throw;
    }
    write_text_file(transcript_file, planned.transcript.dump(2) + "\n");
    const llm::LlmPlanReport& report = planned.report;
    result.complete = report.solved;
    result.rounds = report.rounds;
    result.steps = planned.plan.steps.size();
    result.failure = report.failure;
    for (const llm::RoundReport& round : report.per_round)
      if (round.verdict != llm::RoundVerdict::Accepted)
        result.causes.push_back({round.round, round.cause, join(round.failures, "; ")});
    return result;
  }

  ExperimentRun offline_run(const Recipe& recipe) const {
    const task::PlanResult planned = task::OfflinePlanner(*world_, recipe.targets, request_->offline).plan();
    ExperimentRun result;
    result.run = 1;
    result.complete = planned.solved();
    result.steps = planned.plan.steps.size();
    if (!result.complete) {
      result.failure = planned.reason;
      result.causes.push_back({0, "no plan", planned.reason});
    }
    return result;
  }

  ExperimentCell cell_of(const Recipe& recipe, const std::string& planner) {
    ExperimentCell result{recipe.name, planner, {}};
    if (planner == kOffline) {
      progress_->update(recipe.name + ": " + planner);
      result.runs.push_back(offline_run(recipe));
    } else {
      for (int run = 1; run <= request_->runs; ++run) {
        progress_->update(recipe.name + ": " + planner + " run " + std::to_string(run) + " of " +
                          std::to_string(request_->runs));
        result.runs.push_back(llm_run(recipe, planner, run, planner == kLlmOnly ? 1 : request_->max_rounds));
      }
    }
    size_t complete = 0;
    for (const ExperimentRun& run : result.runs) complete += run.complete;
    progress_->done(recipe.name + ": " + planner + " " + std::to_string(complete) + " of " +
                    std::to_string(result.runs.size()) + " runs complete");
    return result;
  }

 private:
  const ExperimentRequest* request_;
  const task::World* world_;
  Progress* progress_;
};

std::vector<PlannerTotals> totals_of(const std::vector<ExperimentCell>& cells) {
  std::vector<PlannerTotals> totals;
  for (const std::string& planner : experiment_planner_names()) {
    PlannerTotals total{planner, 0, 0, 0, {}};
    std::map<std::string, size_t> causes;
    int rounds_complete = 0;
    for (const ExperimentCell& cell : cells) {
      if (cell.planner != planner) continue;
      for (const ExperimentRun& run : cell.runs) {
        ++total.runs;
        if (run.complete) {
          ++total.complete;
          rounds_complete += run.rounds;
        }
        for (const FailureCause& cause : run.causes) ++causes[cause.kind];
      }
    }
    if (total.complete) total.mean_rounds_complete = static_cast<double>(rounds_complete) / static_cast<double>(total.complete);
    total.causes.assign(causes.begin(), causes.end());
    std::stable_sort(total.causes.begin(), total.causes.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    totals.push_back(std::move(total));
  }
  return totals;
}

json run_json(const ExperimentRun& run) {
  json causes = json::array();
  for (const FailureCause& cause : run.causes)
    causes.push_back({{"round", cause.round}, {"kind", cause.kind}, {"detail", cause.detail}});
  return {{"run", run.run},
          {"complete", run.complete},
          {"rounds", run.rounds},
          {"steps", run.steps},
          {"causes", std::move(causes)},
          {"failure", run.failure},
          {"transcript", run.transcript ? json(run.transcript->generic_string()) : json(nullptr)}};
}

}  // namespace

const std::vector<std::string>& experiment_planner_names() {
  static const std::vector<std::string> names = {kLlmOnly, kLlmFoon, kOffline};
  return names;
}

ExperimentReport run_experiment(const ExperimentRequest& request, Progress& progress) {
  if (request.runs < 1) throw Error(ErrorKind::Usage, "experiment: --runs must be at least 1");
  if (request.max_rounds < 1) throw Error(ErrorKind::Usage, "experiment: --max-rounds must be at least 1");
  if (request.out.empty()) throw Error(ErrorKind::Usage, "experiment: an output folder is required");
  const llm::ChatClient endpoint_check(request.chat);  // Error(Usage) naming what is missing, before any work
  const task::MotionLibrary library =
      task::MotionLibrary::load(request.library.empty() ? task::default_motion_library_path() : request.library);
  const task::Environment environment = task::Environment::load(request.environment, library);
  const task::World world(library, environment);
  const std::vector<Recipe> recipes = load_recipes(request.recipes, library);
  // Every recipe's targets compiled in the kitchen before the first request is sent.
  for (const Recipe& recipe : recipes) task::OfflinePlanner(world, recipe.targets, request.offline);

  std::error_code error;
  std::filesystem::create_directories(request.out / "transcripts", error);
  if (error) throw Error(ErrorKind::Failed, "cannot create the output folder: " + error.message(), Location{request.out.string()});

  ExperimentReport report;
  ExperimentRunner runner(request, world, progress);
  for (const Recipe& recipe : recipes) {
    report.recipes.push_back(recipe.name);
    for (const std::string& planner : experiment_planner_names()) report.cells.push_back(runner.cell_of(recipe, planner));
  }
  report.totals = totals_of(report.cells);
  report.json = request.out / "results.json";
  report.markdown = request.out / "results.md";
  write_text_file(report.json, experiment_json(request, report).dump(2) + "\n");
  write_text_file(report.markdown, experiment_markdown(request, report));
  return report;
}

json experiment_json(const ExperimentRequest& request, const ExperimentReport& report) {
  json recipes = json::array();
  for (const std::string& recipe : report.recipes) {
    json planners = json::object();
    for (const ExperimentCell& cell : report.cells) {
      if (cell.recipe != recipe) continue;
      json runs = json::array();
      size_t complete = 0;
      for (const ExperimentRun& run : cell.runs) {
        runs.push_back(run_json(run));
        complete += run.complete;
      }
      planners[cell.planner] = {{"complete", complete}, {"runs", std::move(runs)}};
    }
    recipes.push_back({{"recipe", recipe}, {"planners", std::move(planners)}});
  }
  json totals = json::object();
  for (const PlannerTotals& total : report.totals) {
    json causes = json::object();
    for (const auto& [kind, count] : total.causes) causes[kind] = count;
    totals[total.planner] = {{"runs", total.runs},
                             {"complete", total.complete},
                             {"success_rate", total.runs ? static_cast<double>(total.complete) / static_cast<double>(total.runs) : 0.0},
                             {"mean_rounds_complete", total.mean_rounds_complete},
                             {"causes", std::move(causes)}};
  }
  return {{"format", "foonkb-experiment/1"},
          {"environment", request.environment.string()},
          {"recipes_folder", request.recipes.string()},
          {"client", request.chat.describe()},
          {"runs", request.runs},
          {"max_rounds", request.max_rounds},
          {"llm_mode", request.per_scene ? "scene" : "recipe"},
          {"planners", experiment_planner_names()},
          {"recipes", std::move(recipes)},
          {"totals", std::move(totals)}};
}

std::string experiment_markdown(const ExperimentRequest& request, const ExperimentReport& report) {
  std::string text = "# Experiment: " + request.chat.model + " at " + request.chat.base_url + "\n\n";
  text += "Kitchen " + request.environment.string() + ", recipes from " + request.recipes.string() + ", " +
          std::to_string(request.runs) + " run" + (request.runs == 1 ? "" : "s") +
          " per LLM planner. llm-only: the few-shot LLM's first reply; llm-foon: at most " +
          std::to_string(request.max_rounds) + " replies" + (request.per_scene ? " per scene" : "") +
          " with FOON validation and feedback, no offline repair; offline: the A* search, one run. LLM conversations: " +
          (request.per_scene ? "one per scene" : "one per recipe") + ".\n\n";
  text += "| recipe | planner | run | complete valid plan | rounds | steps | failure causes |\n";
  text += "|---|---|---|---|---|---|---|\n";
  for (const ExperimentCell& row : report.cells)
    for (const ExperimentRun& run : row.runs)
      text += "| " + row.recipe + " | " + row.planner + " | " + std::to_string(run.run) + " | " +
              (run.complete ? "yes" : "no") + " | " + (row.planner == kOffline ? "-" : std::to_string(run.rounds)) +
              " | " + std::to_string(run.steps) + " | " + table_cell(causes_text(run.causes)) + " |\n";
  text += "\n## Totals\n\n";
  text += "| planner | complete valid plans | success rate | mean rounds of a complete plan | failed rounds by cause |\n";
  text += "|---|---|---|---|---|\n";
  for (const PlannerTotals& total : report.totals) {
    std::string causes;
    for (const auto& [kind, count] : total.causes) causes += (causes.empty() ? "" : ", ") + kind + " " + std::to_string(count);
    text += "| " + total.planner + " | " + std::to_string(total.complete) + "/" + std::to_string(total.runs) + " | " +
            percent(total.complete, total.runs) + " | " +
            (total.planner == kOffline || !total.complete ? "-" : two_decimals(total.mean_rounds_complete)) + " | " +
            table_cell(causes) + " |\n";
  }
  return text;
}

}  // namespace foonkb::pipeline
