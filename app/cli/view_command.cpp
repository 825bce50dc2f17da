// foonkb view: one self-contained HTML page that shows a recipe, a task tree or the whole universe
// as an interactive FOON graph, a plan as a timeline per hand, a trajectory as a 3D animation of the
// two arms in their kitchen (exporters/viewer_page.h, docs/viewer.md).
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/command_line.h"
#include "app/cli/goal_tree.h"
#include "exporters/output_file.h"
#include "exporters/viewer_page.h"
#include "importers/recipe_reader.h"
#include "planner/task/json_input.h"
#include "src/graph/unit_values.h"
#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

struct ViewOptions {
  std::string recipe, kind, tree;
  GoalTreeOptions goal;
  bool universe = false;
  std::string plan, trajectory, environment, robot, out;
};

// The graph the options name, with the page's title; null when they name none.
nlohmann::json graph_of(const GlobalOptions& global, const ViewOptions& options, std::string& title) {
  if (!options.tree.empty()) {
    title = std::filesystem::path(options.tree).stem().string();
    return viewer_graph_json(universe_of(read_recipe_file(options.tree).recipe), false);
  }
  if (!options.goal.goal.empty()) {
    const GoalTree found = retrieve_goal_tree(global.database_path(), options.goal);
    title = "tree of " + options.goal.goal;
    return viewer_graph_json(universe_of(recipe_of(found.universe, found.tree)), false);
  }
  if (options.recipe.empty() && !options.universe) return nullptr;
  Store store = Store::open(global.existing_database());
  if (options.universe) {
    title = "universe";
    return viewer_graph_json(store.universe(), true);
  }
  title = options.recipe;
  return viewer_graph_json(universe_of(chosen_recipe(store, options.recipe, options.kind)), false);
}

// X.segments.json beside the trajectory X.json, as `motion --out` writes them; a null document when absent.
ViewerInput segments_beside(const std::filesystem::path& trajectory) {
  std::filesystem::path segments = trajectory;
  segments.replace_extension(".segments.json");
  if (!std::filesystem::exists(segments)) return {};
  return {read_json_file(segments, "trajectory segments file"), segments.string()};
}

void run(const GlobalOptions& global, const ViewOptions& options) {
  if (options.tree.empty() && options.goal.goal.empty() && options.recipe.empty() && !options.universe &&
      options.plan.empty() && options.trajectory.empty())
    throw Error(ErrorKind::Usage, "name what to view: --recipe, --goal, --tree, --universe, --plan or --trajectory");
  require_viewer_built();

  ViewerData data;
  data.graph = graph_of(global, options, data.title);
  if (!options.plan.empty()) {
    data.plan = viewer_plan_json(read_json_file(options.plan, "plan file"), options.plan);
    if (data.title.empty()) data.title = std::filesystem::path(options.plan).stem().string();
  }
  if (!options.trajectory.empty()) {
    const std::string robot = options.robot.empty() ? task::default_data_file("robot/dual_ur3e.json").string() : options.robot;
    data.trajectory = viewer_trajectory_json(
        {read_json_file(options.trajectory, "trajectory file"), options.trajectory},
        segments_beside(options.trajectory), {read_json_file(robot, "robot model"), robot},
        options.environment.empty() ? ViewerInput{} : ViewerInput{read_json_file(options.environment, "kitchen file"), options.environment});
    if (data.title.empty()) data.title = std::filesystem::path(options.trajectory).stem().string();
  }
  write_output_file(options.out, [&](std::ostream& out) { write_viewer_page(out, data); });
  std::cout << "wrote " << options.out << "\n";
  exit_without_teardown();
}

}  // namespace

void add_view_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* command = app.add_subcommand(
      "view", "Write one self-contained HTML page that shows a recipe, tree or the universe, a plan and a trajectory");
  CLI::Option* recipe = command->add_option("--recipe", options->recipe, "Show this recipe as a FOON graph (see foonkb recipes)");
  command->add_option("--kind", options->kind, "With --recipe: the source of this kind when several share the name")
      ->needs(recipe);
  CLI::Option* goal = add_goal_tree_options(*command, options->goal);
  goal->description("Show the task tree of this goal as a FOON graph, retrieved as foonkb tree does");
  CLI::Option* tree = command->add_option("--tree", options->tree, "Show the task tree in this file (written by foonkb tree --out)");
  CLI::Option* universe = command->add_flag(
      "--universe", options->universe, "Show the whole universe: a search and the neighbourhood of the node chosen");
  recipe->excludes(goal)->excludes(tree)->excludes(universe);
  goal->excludes(tree)->excludes(universe);
  tree->excludes(universe);
  command->add_option("--plan", options->plan, "Show this plan or cook script (JSON) as a timeline per hand");
  CLI::Option* trajectory = command->add_option(
      "--trajectory", options->trajectory, "Show this trajectory (foonkb motion --out) as a 3D animation of the arms");
  command->add_option("--env", options->environment, "With --trajectory: the kitchen (environment JSON) whose objects to show")
      ->needs(trajectory);
  command->add_option("--robot", options->robot, "With --trajectory: the robot model (default data/robot/dual_ur3e.json)")
      ->needs(trajectory);
  command->add_option("--out", options->out, "The page to write")->required();
  command->callback([options, &global] { run(global, *options); });
}

}  // namespace foonkb::cli
