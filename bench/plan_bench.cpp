// Task planning speed and the paper's table. For every recipe in data/recipes/*/targets.json in the
// dual UR3e kitchen: offline plan steps, whether the plan is proven shortest, states expanded, plan
// time (targets compiled and plan searched, as `foonkb plan` does) p50/p99 and plans per second; validator steps checked per second over the offline plans, on
// resolved actions (the planners' hot path) and on named steps (`foonkb validate`); then the table
// (recipes planned, success rate, re-planning rounds) for the offline planner and, when an
// endpoint is given, for the LLM with validation feedback (`llm`: at most --max-rounds replies, no
// offline repair, so a success is the LLM's own) and without (`llm --no-validate`: its first reply,
// judged by the validator afterwards). Then a growing family, the k-vegetable salad for k = 1..--salad-max
// (each vegetable cut on the board and put in the bowl, one scene each, then tossed in a last scene),
// generated in code from the dual UR3e kitchen (bench/salad_family.h): steps, the planner's lower bound, proof, states
// expanded and the median plan time of --salad-runs plans per k. Run from the project root. One line per figure.
// Usage: plan_bench [--runs N] [--seconds S] [--max-expansions N] [--proof-expansions N]
//                   [--suffix-expansions N] [--improve-expansions N] [--recipe NAME]... [--salad-max K] [--salad-runs N] [--no-salad]
//                   [--salad-whole-kitchen]
//                   [--llm-url URL] [--model M] [--max-rounds N] [--timeout S]
// The endpoint also comes from FOONKB_LLM_URL / FOONKB_LLM_MODEL, the key from FOONKB_LLM_API_KEY.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/pipeline/task_planners.h"
#include "bench/measure.h"
#include "bench/salad_family.h"
#include "planner/llm/chat_client.h"
#include "planner/llm/llm_planner.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/offline_planner.h"
#include "planner/task/task_planner.h"
#include "planner/task/validator.h"
#include "src/model/error.h"
#include "src/model/input_file.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

struct BenchOptions {
  size_t runs = 50;             // offline plans per recipe at most
  double seconds = 2.0;         // offline time per recipe at most (at least 3 runs when a plan is fast)
  size_t max_expansions = task::PlannerSettings{}.max_expansions;
  size_t proof_expansions = task::PlannerSettings{}.proof_expansions;
  size_t suffix_expansions = task::PlannerSettings{}.suffix_expansions;
  size_t improve_expansions = task::PlannerSettings{}.improve_expansions;
  std::vector<std::string> recipes;  // empty: every folder in data/recipes
  llm::ChatSettings chat;
  int max_rounds = llm::LlmPlannerSettings{}.max_rounds;
  size_t salad_max = 12;  // largest k of the salad family; 0 skips it
  size_t salad_runs = 3;  // plans per k, timed for the median
  bench::SaladKitchen salad_kitchen = bench::SaladKitchen::Utensils;
};

task::PlannerSettings planner_settings(const BenchOptions& options) {
  task::PlannerSettings settings;
  settings.max_expansions = options.max_expansions;
  settings.proof_expansions = options.proof_expansions;
  settings.suffix_expansions = options.suffix_expansions;
  settings.improve_expansions = options.improve_expansions;
  return settings;
}

std::string shortest_text(const task::PlanResult& result) {
  if (result.status == task::PlanStatus::ProvenShortest) return "proven shortest";
  if (result.fewest_possible > 0)
    return "NOT proven shortest (no plan has fewer than " + std::to_string(result.fewest_possible) + ")";
  return "NOT proven shortest";
}

std::string solved_text(const task::PlanResult& result) {
  return result.solved() ? "solved" : "NOT solved (" + result.reason + ")";
}

struct Recipe {
  std::string name;
  task::Targets targets;
  std::optional<task::PlanResult> offline;  // the first offline plan
};

// One row of the paper's table.
struct TableRow {
  std::string planner;
  size_t recipes = 0, planned = 0;
  double rounds = 0;  // re-planning rounds, summed over the recipes
  double seconds = 0;
};

void print_row(const TableRow& row) {
  std::printf("table %-18s recipes planned %zu/%zu, success rate %.0f%%, re-planning rounds %.2f per recipe, %.3f s per recipe\n",
              row.planner.c_str(), row.planned, row.recipes,
              row.recipes ? 100.0 * static_cast<double>(row.planned) / static_cast<double>(row.recipes) : 0.0,
              row.recipes ? row.rounds / static_cast<double>(row.recipes) : 0.0,
              row.recipes ? row.seconds / static_cast<double>(row.recipes) : 0.0);
}

TableRow bench_offline(const task::World& world, std::vector<Recipe>& recipes, const BenchOptions& options) {
  const task::PlannerSettings settings = planner_settings(options);
  TableRow row{"offline", recipes.size(), 0, 0, 0};
  for (Recipe& recipe : recipes) {
    std::vector<double> times;
    const auto budget_start = Clock::now();
    while (times.size() < options.runs && (times.size() < 3 || seconds_since(budget_start) < options.seconds)) {
      const auto start = Clock::now();
      task::PlanResult result = task::OfflinePlanner(world, recipe.targets, settings).plan();
      times.push_back(seconds_since(start));
      if (!recipe.offline) recipe.offline = std::move(result);
      if (times.back() > options.seconds) break;  // a slow plan is timed once
    }
    const task::PlanResult& first = *recipe.offline;
    double total = 0;
    for (double t : times) total += t;
    std::printf("offline %-14s %s, %zu steps, %s, %zu states expanded; %zu runs: p50 %.3f ms, p99 %.3f ms, %.1f plans/s\n",
                recipe.name.c_str(), solved_text(first).c_str(), first.plan.steps.size(), shortest_text(first).c_str(),
                first.expansions, times.size(), percentile(times, 0.5) * 1e3,
                percentile(times, 0.99) * 1e3, static_cast<double>(times.size()) / total);
    if (first.solved()) ++row.planned;
    row.seconds += percentile(times, 0.5);
  }
  return row;
}

void bench_validator(const task::World& world, const std::vector<Recipe>& recipes) {
  const task::Validator validator(world);
  std::vector<const task::PlanResult*> plans;
  for (const Recipe& recipe : recipes)
    if (recipe.offline && recipe.offline->solved() && !recipe.offline->actions.empty()) plans.push_back(&*recipe.offline);
  if (plans.empty()) {
    std::printf("validator: no offline plan to check\n");
    return;
  }
  // Resolved actions, as the planners check them.
  size_t steps = 0, failures = 0;
  const auto start = Clock::now();
  while (seconds_since(start) < 1.0) {
    for (int repeat = 0; repeat < 100; ++repeat)
      for (const task::PlanResult* plan : plans) {
        task::WorldState state = world.initial_state();
        for (size_t i = 0; i < plan->actions.size(); ++i)
          if (validator.step(state, plan->actions[i], i)) ++failures;
        steps += plan->actions.size();
      }
  }
  const double elapsed = seconds_since(start);
  std::printf("validator resolved actions: %zu steps in %.3f s, %.2f M steps/s (%zu failures, must be 0)\n", steps,
              elapsed, static_cast<double>(steps) / elapsed / 1e6, failures);
  // Named steps, as `foonkb validate` checks a plan file.
  size_t named = 0;
  const auto named_start = Clock::now();
  while (seconds_since(named_start) < 1.0)
    for (const task::PlanResult* plan : plans) {
      if (!validator.validate(plan->plan).ok()) ++failures;
      named += plan->plan.steps.size();
    }
  const double named_elapsed = seconds_since(named_start);
  std::printf("validator named steps: %zu steps in %.3f s, %.2f M steps/s (%zu failures, must be 0)\n", named,
              named_elapsed, static_cast<double>(named) / named_elapsed / 1e6, failures);
}

// `validate`: feedback and re-planning for up to max_rounds replies; otherwise the first reply only.
TableRow bench_llm(const task::World& world, const std::vector<Recipe>& recipes, const BenchOptions& options,
                   bool validate) {
  TableRow row{validate ? "llm" : "llm --no-validate", recipes.size(), 0, 0, 0};
  pipeline::TaskPlannerSettings settings;
  settings.chat = options.chat;
  settings.max_rounds = validate ? options.max_rounds : 1;
  settings.repair = false;
  settings.offline.max_expansions = options.max_expansions;
  const std::unique_ptr<task::TaskPlanner> planner = pipeline::make_task_planner("llm", settings);
  for (const Recipe& recipe : recipes) {
    const auto start = Clock::now();
    task::PlannerOutcome outcome;
    std::string failed;  // the endpoint failed, or the targets do not compile in this kitchen
    try {
      outcome = planner->plan(world, recipe.targets);
      if (outcome.status == task::OutcomeStatus::EndpointFailed) failed = outcome.failure;
    } catch (const Error& error) {
      failed = error.what();
    }
    const double elapsed = seconds_since(start);
    row.seconds += elapsed;
    if (!failed.empty()) {
      std::printf("%-17s %-14s failed: %s\n", row.planner.c_str(), recipe.name.c_str(), failed.c_str());
      continue;
    }
    std::printf("%-17s %-14s %s, %zu rounds, %zu steps, %.1f s%s%s\n", row.planner.c_str(), recipe.name.c_str(),
                outcome.solved() ? "solved" : "NOT solved", outcome.rounds + 1, outcome.plan.steps.size(), elapsed,
                outcome.solved() ? "" : ": ", outcome.failure.c_str());
    if (outcome.solved()) ++row.planned;
    row.rounds += static_cast<double>(outcome.rounds);
  }
  return row;
}

// One line per k: how far the plan is from the planner's own lower bound as the recipe grows.
void bench_salad_family(const task::MotionLibrary& library, const nlohmann::json& kitchen,
                        const BenchOptions& options) {
  const task::PlannerSettings settings = planner_settings(options);
  for (size_t k = 1; k <= options.salad_max; ++k) {
    const std::string name = "salad_" + std::to_string(k);
    const task::Environment environment = task::Environment::parse(salad_environment(kitchen, k, options.salad_kitchen), name, library);
    const task::World world(library, environment);
    const task::Targets targets = task::Targets::parse(salad_targets(k), name, library);
    std::optional<task::PlanResult> first;
    std::vector<double> times;
    for (size_t run = 0; run < options.salad_runs; ++run) {
      const auto start = Clock::now();
      task::PlanResult result = task::OfflinePlanner(world, targets, settings).plan();
      times.push_back(seconds_since(start));
      if (!first) first = std::move(result);
    }
    const size_t steps = first->plan.steps.size();
    std::string over_bound;  // the gap to the lower bound, the 15 % target
    if (first->solved() && first->fewest_possible > 0) {
      char text[48];
      std::snprintf(text, sizeof text, " (%.0f%% over it)",
                    100.0 * (static_cast<double>(steps) / static_cast<double>(first->fewest_possible) - 1.0));
      over_bound = text;
    }
    std::printf("salad k=%-2zu %2zu scenes, %2zu objects: %s, %zu steps, fewest possible %zu%s, %s, %zu states expanded; "
                "%zu runs: median %.3f ms\n",
                k, targets.scenes.size(), environment.objects.size(), solved_text(*first).c_str(), steps,
                first->fewest_possible, over_bound.c_str(), shortest_text(*first).c_str(), first->expansions,
                times.size(), percentile(times, 0.5) * 1e3);
  }
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions options;
  CLI::App app("Offline planner speed per recipe, validator steps per second, the paper's table (offline, llm)");
  app.add_option("--runs", options.runs, "offline plans per recipe at most")->check(CLI::PositiveNumber);
  app.add_option("--seconds", options.seconds, "offline time per recipe at most");
  app.add_option("--max-expansions", options.max_expansions, "planner expansion budget");
  app.add_option("--proof-expansions", options.proof_expansions, "states the shortest-plan proof may take");
  app.add_option("--suffix-expansions", options.suffix_expansions, "states the shortening of plan rests may take");
  app.add_option("--improve-expansions", options.improve_expansions,
                 "states the weighted searches for a plan shorter than an unproven one may take");
  app.add_option("--recipe", options.recipes, "recipe folder under data/recipes (repeatable; default all)");
  app.add_option("--llm-url", options.chat.base_url, "OpenAI-compatible base URL for the llm rows");
  app.add_option("--model", options.chat.model, "model for the llm rows");
  app.add_option("--max-rounds", options.max_rounds, "LLM re-planning rounds");
  app.add_option("--salad-max", options.salad_max, "largest k of the k-vegetable salad family (at most 12)")
      ->check(CLI::Range(size_t{1}, salad_vegetables.size()));
  app.add_option("--salad-runs", options.salad_runs, "plans per salad, timed for the median")->check(CLI::PositiveNumber);
  bool no_salad = false;
  app.add_flag("--no-salad", no_salad, "skip the salad family");
  bool whole_kitchen = false;
  app.add_flag("--salad-whole-kitchen", whole_kitchen,
               "the salads keep every object of the kitchen (16 + k), not only their utensils (4 + k)");
  int timeout_seconds = 0;
  app.add_option("--timeout", timeout_seconds, "LLM request timeout in seconds")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  if (no_salad) options.salad_max = 0;
  if (whole_kitchen) options.salad_kitchen = bench::SaladKitchen::Whole;
  if (timeout_seconds > 0) options.chat.total_timeout = std::chrono::milliseconds(timeout_seconds * 1000);
  options.chat.fill_from_environment();
  try {
    const std::filesystem::path data = "data";
    if (!std::filesystem::is_directory(data / "recipes")) {
      std::fprintf(stderr, "plan_bench: run from the project root (data/recipes not found)\n");
      return 1;
    }
    const task::MotionLibrary library = task::MotionLibrary::load(data / "motion_library.json");
    const std::filesystem::path kitchen_file = data / "environments" / "dual_ur3e.json";
    const task::Environment environment = task::Environment::load(kitchen_file, library);
    const task::World world(library, environment);

    std::vector<std::string> names = options.recipes;
    if (names.empty())
      for (const auto& entry : std::filesystem::directory_iterator(data / "recipes"))
        if (std::filesystem::exists(entry.path() / "targets.json")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::vector<Recipe> recipes;
    for (const std::string& name : names)
      recipes.push_back(Recipe{name, task::Targets::load(data / "recipes" / name / "targets.json", library), {}});

    std::vector<TableRow> table = {bench_offline(world, recipes, options)};
    bench_validator(world, recipes);
    if (!options.chat.base_url.empty() && !options.chat.model.empty()) {
      table.push_back(bench_llm(world, recipes, options, true));
      table.push_back(bench_llm(world, recipes, options, false));
    } else {
      std::printf("llm: no endpoint (--llm-url and --model, or FOONKB_LLM_URL and FOONKB_LLM_MODEL); rows skipped\n");
    }
    for (const TableRow& row : table) print_row(row);
    if (options.salad_max > 0) bench_salad_family(library, read_json_file(kitchen_file, "kitchen file"), options);
  } catch (const Error& error) {
    std::fprintf(stderr, "plan_bench: %s\n", error.what());
    return static_cast<int>(error.kind());
  }
  return 0;
}
