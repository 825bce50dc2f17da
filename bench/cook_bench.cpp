// cook over the corpus: every tagged final dish of the FOON corpus (the goals its recipes tag), each
// in the kitchen `foonkb kitchen` lays out for it, cooked as `foonkb cook` does (the offline planner,
// nothing merged). Per goal: tree units, robot units, human units, plan steps, whether every robot
// plan was validated, and the time of each stage (kitchen, cook); then the totals: goals with a
// script, the share of tree units done by the robot, end-to-end time p50/p95, and a count per reason
// of every failure and every human step. Then, as `motion` would (cook itself leaves motion out),
// every robot segment is motion-planned in the kitchen as it stood before it: the steps with a
// motion, the goals whose chain is complete (a script, every robot step with a motion) and the
// first failure's reason per kind. Run from the project root; the corpus from --corpus or
// $FOON_CORPUS_DIR.
// Usage: cook_bench [--corpus DIR] [--work DIR] [--max-expansions N] [--no-motion] [--quiet] [--only TEXT]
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
#include "planner/motion/segment_chain.h"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cook every tagged final dish of the corpus in its generated kitchen"};
  std::string corpus = std::getenv("FOON_CORPUS_DIR") ? std::getenv("FOON_CORPUS_DIR") : "";
  std::string work = (std::filesystem::temp_directory_path() / "cook_bench").string();
  size_t max_expansions = pipeline::CookRequest{}.planner_settings.offline.max_expansions;
  bool quiet = false, no_motion = false, failure_lines = false;
  std::string only;
  app.add_option("--corpus", corpus, "FOON corpus folder (default $FOON_CORPUS_DIR)");
  app.add_option("--work", work, "scratch folder for the database, kitchens and scripts");
  app.add_option("--max-expansions", max_expansions, "offline search limit in states");
  app.add_flag("--no-motion", no_motion, "skip motion planning");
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

  const task::MotionLibrary library = task::MotionLibrary::load(task::default_motion_library_path());
  const motion::RobotModel robot = motion::load_robot_model(motion::default_robot_model_path());
  size_t scripted = 0, all_units = 0, robot_units = 0, human_units = 0, actions = 0, robot_complete = 0;
  size_t moved_steps = 0, complete_chains = 0, robot_chains = 0, actionless_units = 0;
  std::vector<double> kitchen_times, cook_times, motion_times, total_times;
  std::map<std::string, size_t> failures, human_reasons, motion_failures;
  if (!quiet) std::printf("%-44s %5s %5s %5s %6s %9s %9s %9s  %s\n", "goal", "units", "robot", "human", "steps", "validated",
                          "kitchen_s", "cook_s", "result");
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
      }
      // The segments in turn, each from the solid kitchen the one before left, carried past the human
      // steps between them.
      bool chain = !no_motion;
      const auto motion_start = Clock::now();
      if (!no_motion) {
        try {
          std::vector<motion::ChainSegment> segments;
          for (const pipeline::RobotSegment& segment : report.segments) segments.push_back({segment.kitchen, segment.plan});
          for (const motion::PlanMotions& motions : motion::plan_segment_chain(robot, library, segments, motion::StepPlannerSettings{})) {
            for (const motion::StepMotion& step : motions.steps) moved_steps += step.solved ? 1 : 0;
            if (motions.solved()) continue;
            chain = false;
            ++motion_failures[reason_kind(motions.steps.back().failure)];
            if (failure_lines)
              std::printf("motion failure of %s, step %d (%s): %s\n", goal_recipes[i].c_str(), motions.steps.back().step + 1,
                          motions.steps.back().name.c_str(), motions.steps.back().failure.c_str());
          }
        } catch (const Error& error) {
          chain = false;
          ++motion_failures[reason_kind(error.message())];
          if (failure_lines) std::printf("motion failure of %s: %s\n", goal_recipes[i].c_str(), error.what());
        }
      }
      if (!no_motion) motion_times.push_back(seconds_since(motion_start));
      complete_chains += chain ? 1 : 0;
      robot_chains += chain && report.robot_units > 0 ? 1 : 0;
      total_times.push_back(seconds_since(start));
      kitchen_times.push_back(kitchen_seconds);
      cook_times.push_back(cook_seconds);
      if (!quiet)
        std::printf("%-44.44s %5zu %5zu %5zu %6zu %9s %9.3f %9.3f  %s\n", (goal_recipes[i] + ": " + goals[i].goal).c_str(),
                    report.steps.size(), report.robot_units, report.human_units, report.actions, "yes", kitchen_seconds,
                    cook_seconds, result.c_str());
    } catch (const Error& error) {
      result = error.message();
      ++failures[reason_kind(result)];
      total_times.push_back(seconds_since(start));
      if (!quiet)
        std::printf("%-44.44s %5s %5s %5s %6s %9s %9.3f %9.3f  failed: %s\n", (goal_recipes[i] + ": " + goals[i].goal).c_str(),
                    "-", "-", "-", "-", "no", kitchen_seconds, cook_seconds, result.c_str());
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
  for (const auto& [reason, count] : motion_failures) std::printf("motion failure: %zu x %s\n", count, reason.c_str());
  return 0;
}
