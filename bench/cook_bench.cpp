// cook over the corpus: every tagged final dish of the FOON corpus (the goals its recipes tag), each
// in the kitchen `foonkb kitchen` lays out for it, cooked as `foonkb cook` does (the offline planner,
// nothing merged), its robot segments motion-planned by cook as they are planned, a step without a
// motion fed back to the task planner. Per goal: tree units, robot units, human units, plan steps,
// whether every robot plan was validated, steps with a motion, and the time of each stage (kitchen,
// cook with its motion planning); then the totals: goals with a script, the share of tree units
// done by the robot, the steps with a motion, the goals whose chain is complete (a script, every
// robot step with a motion), the units handed to a human for lack of a motion, the re-planning
// rounds, end-to-end time p50/p95, and a count per reason of every failure, every human step, every
// motion failure fed back and every one that sent a unit to a human. Run from the project root; the
// corpus from --corpus or $FOON_CORPUS_DIR.
// Usage: cook_bench [--corpus DIR] [--work DIR] [--max-expansions N] [--no-motion] [--motion-rounds N] [--quiet]
//                   [--only TEXT] [--failure-lines]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/pipeline/cook.h"
#include "app/pipeline/kitchen_for_tree.h"
#include "bench/measure.h"
#include "importers/recipe_reader.h"
#include "src/graph/state_syntax.h"
#include "src/model/error.h"
#include "src/store/store.h"

using namespace foonkb;
using namespace foonkb::bench;

namespace {

// A reason's kind: its text up to the first detail (a colon or an opening parenthesis), so that
// reasons of one kind count together.
std::string reason_kind(const std::string& reason) {
  const size_t end = reason.find_first_of(":(");
  std::string kind = reason.substr(0, end);
  while (!kind.empty() && kind.back() == ' ') kind.pop_back();
  return kind.size() > 90 ? kind.substr(0, 90) : kind;
}

// A motion failure's kind: its reason without the thing, the spot and the share of a line.
std::string motion_failure_kind(const std::string& failure) {
  if (failure.starts_with("no IK solution for the ")) return failure.substr(0, failure.find(" pose") + 5);
  if (failure.starts_with("no free spot within reach")) return "no free spot within reach";
  if (failure.starts_with("straight-line move")) return "straight-line move cut short";
  if (failure.starts_with("no path for")) return "no path within the planner's limits";
  return reason_kind(failure);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cook every tagged final dish of the corpus in its generated kitchen"};
  std::string corpus = std::getenv("FOON_CORPUS_DIR") ? std::getenv("FOON_CORPUS_DIR") : "";
  std::string work = (std::filesystem::temp_directory_path() / "cook_bench").string();
  size_t max_expansions = pipeline::CookRequest{}.planner_settings.offline.max_expansions;
  int motion_rounds = pipeline::CookRequest{}.motion_rounds;
  bool quiet = false, no_motion = false, failure_lines = false;
  std::string only;
  app.add_option("--corpus", corpus, "FOON corpus folder (default $FOON_CORPUS_DIR)");
  app.add_option("--work", work, "scratch folder for the database, kitchens and scripts");
  app.add_option("--max-expansions", max_expansions, "offline search limit in states");
  app.add_flag("--no-motion", no_motion, "skip motion planning");
  app.add_option("--motion-rounds", motion_rounds, "task-level re-plans of a segment after a step without a motion");
  app.add_flag("--quiet", quiet, "totals only");
  app.add_option("--only", only, "cook only the goals of recipes whose name contains TEXT");
  app.add_flag("--failure-lines", failure_lines, "print every motion failure whole, with its goal and step");
  CLI11_PARSE(app, argc, argv);
  if (corpus.empty()) {
    std::fprintf(stderr, "cook_bench: no corpus (--corpus or FOON_CORPUS_DIR)\n");
    return 1;
  }

  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work);
  const std::filesystem::path database = std::filesystem::path(work) / "kb.db";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(corpus))
    if (entry.path().extension() == ".txt" && entry.path().filename() != "README.txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  {
    Store store = Store::open(database);
    store.transaction([&] {
      for (const auto& file : files) {
        try {
          store.merge(read_recipe_file(file, ReadOptions{.skip_bad_units = true}).recipe);
        } catch (const Error& error) {
          std::printf("import skipped: %s\n", error.what());
        }
      }
    });
  }
  // The tagged goals, one a recipe goal, in source order.
  std::vector<pipeline::DishQuery> goals;
  std::vector<std::string> goal_recipes;
  {
    const Universe universe = Store::open(database).universe();
    for (const UniverseRecipe& recipe : universe.recipes)
      for (const RecipeGoal& goal : recipe.goals) {
        if (recipe.name.find(only) == std::string::npos) continue;
        pipeline::DishQuery query;
        query.goal = universe.objects[goal.object].label;
        for (const State& state : universe.objects[goal.object].states) query.states.push_back(state_text(state));
        goals.push_back(query);
        goal_recipes.push_back(recipe.name);
      }
  }

  size_t scripted = 0, all_units = 0, robot_units = 0, human_units = 0, actions = 0, robot_complete = 0;
  size_t moved_steps = 0, complete_chains = 0, robot_chains = 0, actionless_units = 0, no_motion_units = 0, rounds = 0;
  std::vector<double> kitchen_times, cook_times, motion_times, total_times;
  std::map<std::string, size_t> failures, human_reasons, fed_back, no_motion_reasons;
  if (!quiet) std::printf("%-44s %5s %5s %5s %6s %9s %6s %9s %9s  %s\n", "goal", "units", "robot", "human", "steps", "validated",
                          "moved", "kitchen_s", "cook_s", "result");
  for (size_t i = 0; i < goals.size(); ++i) {
    const std::string stem = std::filesystem::path(work) / ("goal_" + std::to_string(i + 1));
    const auto start = Clock::now();
    std::string result = "ok";
    double kitchen_seconds = 0, cook_seconds = 0;
    pipeline::ProgressLog progress;
    try {
      pipeline::KitchenRequest kitchen;
      kitchen.dish = goals[i];
      kitchen.out = stem + "_kitchen.json";
      pipeline::generate_kitchen(kitchen, database, progress);
      kitchen_seconds = seconds_since(start);
      const auto cook_start = Clock::now();
      pipeline::CookRequest request;
      request.dish = goals[i];
      request.environment = kitchen.out;
      request.out = stem + "_script.json";
      request.merge = false;
      request.planner_settings.offline.max_expansions = max_expansions;
      request.motion = !no_motion;
      request.motion_rounds = motion_rounds;
      const pipeline::CookReport report = pipeline::cook(request, database, progress);
      cook_seconds = seconds_since(cook_start);
      ++scripted;
      all_units += report.steps.size();
      robot_units += report.robot_units;
      human_units += report.human_units;
      actions += report.actions;
      if (report.robot_units > 0) ++robot_complete;
      for (const pipeline::CookStep& step : report.steps) {
        if (!step.by_robot) ++human_reasons[reason_kind(step.reason)];
        if (step.by_robot && step.actions.empty()) ++actionless_units;
        if (step.for_lack_of_motion) ++no_motion_reasons[motion_failure_kind(step.reason.substr(std::string("no motion: ").size()))];
        if (step.for_lack_of_motion && failure_lines)
          std::printf("no motion for %s, unit %s: %s\n", goal_recipes[i].c_str(), step.origin.c_str(), step.reason.c_str());
      }
      for (const std::string& failure : report.fed_back) {
        ++fed_back[motion_failure_kind(failure)];
        if (failure_lines) std::printf("fed back for %s: %s\n", goal_recipes[i].c_str(), failure.c_str());
      }
      moved_steps += report.moved_actions;
      no_motion_units += report.no_motion_units;
      rounds += report.motion_rounds;
      if (report.motion_planned) motion_times.push_back(report.motion_seconds);
      const bool chain = report.motion_planned && report.moved_actions == report.actions;
      complete_chains += chain ? 1 : 0;
      robot_chains += chain && report.robot_units > 0 ? 1 : 0;
      total_times.push_back(seconds_since(start));
      kitchen_times.push_back(kitchen_seconds);
      cook_times.push_back(cook_seconds);
      if (!quiet)
        std::printf("%-44.44s %5zu %5zu %5zu %6zu %9s %6zu %9.3f %9.3f  %s\n", (goal_recipes[i] + ": " + goals[i].goal).c_str(),
                    report.steps.size(), report.robot_units, report.human_units, report.actions, "yes", report.moved_actions,
                    kitchen_seconds, cook_seconds, result.c_str());
    } catch (const Error& error) {
      result = error.message();
      ++failures[reason_kind(result)];
      total_times.push_back(seconds_since(start));
      if (!quiet)
        std::printf("%-44.44s %5s %5s %5s %6s %9s %6s %9.3f %9.3f  failed: %s\n", (goal_recipes[i] + ": " + goals[i].goal).c_str(),
                    "-", "-", "-", "-", "no", "-", kitchen_seconds, cook_seconds, result.c_str());
    }
  }

  std::printf("goals: %zu\n", goals.size());
  std::printf("goals with a script (every robot plan validated): %zu (%.1f %%)\n", scripted,
              goals.empty() ? 0.0 : 100.0 * static_cast<double>(scripted) / static_cast<double>(goals.size()));
  std::printf("goals with at least one robot unit: %zu\n", robot_complete);
  std::printf("tree units: %zu, by the robot: %zu (%.1f %%), by a human: %zu\n", all_units, robot_units,
              all_units ? 100.0 * static_cast<double>(robot_units) / static_cast<double>(all_units) : 0.0, human_units);
  std::printf("robot units with no action of their own (an earlier action already made their state): %zu\n",
              actionless_units);
  if (no_motion) {
    std::printf("robot plan steps: %zu; steps with a motion: not measured (--no-motion)\n", actions);
  } else {
    std::printf("robot plan steps: %zu; steps with a motion: %zu (%.1f %%)\n", actions, moved_steps,
                actions ? 100.0 * static_cast<double>(moved_steps) / static_cast<double>(actions) : 0.0);
    std::printf("goals completing the chain (script, every robot step with a motion): %zu (%.1f %%)\n", complete_chains,
                goals.empty() ? 0.0 : 100.0 * static_cast<double>(complete_chains) / static_cast<double>(goals.size()));
    std::printf("of them with at least one robot unit: %zu\n", robot_chains);
    std::printf("units handed to a human for lack of a motion: %zu; re-planning rounds: %zu\n", no_motion_units, rounds);
  }
  if (!total_times.empty()) {
    std::printf("end-to-end s per goal: p50 %.3f, p95 %.3f, max %.3f\n", percentile(total_times, 0.5),
                percentile(total_times, 0.95), *std::max_element(total_times.begin(), total_times.end()));
  }
  if (!kitchen_times.empty())
    std::printf("stage s p50: kitchen %.3f, cook %.3f, motion %.3f\n", percentile(kitchen_times, 0.5),
                percentile(cook_times, 0.5), motion_times.empty() ? 0.0 : percentile(motion_times, 0.5));
  for (const auto& [reason, count] : failures) std::printf("failure: %zu x %s\n", count, reason.c_str());
  for (const auto& [reason, count] : human_reasons) std::printf("human step: %zu x %s\n", count, reason.c_str());
  for (const auto& [reason, count] : fed_back) std::printf("motion failure fed back: %zu x %s\n", count, reason.c_str());
  for (const auto& [reason, count] : no_motion_reasons) std::printf("no motion, to a human: %zu x %s\n", count, reason.c_str());
  return 0;
}
