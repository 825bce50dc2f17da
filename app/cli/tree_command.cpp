// foonkb tree: the task tree that makes a goal from what a kitchen has.
#include <iostream>
#include <memory>

#include "exporters/foon_json_exporter.h"
#include "exporters/output_file.h"
#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/command_line.h"
#include "app/cli/goal_tree.h"
#include "src/graph/retrieval.h"
#include "src/graph/state_syntax.h"
#include "src/graph/unit_values.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

struct TreeOptions {
  GoalTreeOptions goal;
  std::string out;
  bool json = false;
};

std::string side_text(const Universe& universe, const std::vector<UnitEdge>& side) {
  std::string text;
  for (size_t i = 0; i < side.size(); ++i) {
    text += (i ? " + " : "") + object_text(universe.objects[side[i].object]);
    if (side[i].in_motion) text += " (in motion)";
  }
  return text;
}

void print_tree(std::ostream& out, const Universe& universe, size_t kitchen_objects, bool default_kitchen,
                const Goal& goal, const TaskTree& tree) {
  out << "goal: " << object_text(goal.node) << " (level " << static_cast<int>(goal.level) << ")\n"
      << "makes: " << object_text(universe.objects[tree.goal]) << "\n"
      << "strategy: " << tree.strategy << ", kitchen: " << (default_kitchen ? "the recipes' starting items, " : "")
      << kitchen_objects << " object nodes\n";
  for (size_t step = 0; step < tree.units.size(); ++step) {
    const UniverseUnit& unit = universe.units[tree.units[step]];
    out << "  " << step + 1 << ". " << unit.motion << " (unit " << unit.id << ")\n"
        << "       " << side_text(universe, unit.inputs) << "\n"
        << "    -> " << side_text(universe, unit.outputs) << "\n";
  }
  if (tree.units.empty()) out << "  (the kitchen has it already)\n";
  out << "total: " << tree.units.size() << " units, cost " << tree.cost << ", " << tree.from_kitchen.size()
      << " object nodes from the kitchen\n";
}

Json tree_json(const Universe& universe, const Goal& goal, const TaskTree& tree) {
  Json steps = Json::array();
  for (size_t unit_index : tree.units) {
    const UniverseUnit& unit = universe.units[unit_index];
    auto side = [&](const std::vector<UnitEdge>& edges) {
      Json nodes = Json::array();
      for (const UnitEdge& edge : edges) {
        Json node = object_json(universe.objects[edge.object]);
        node["in_motion"] = edge.in_motion;
        nodes.push_back(std::move(node));
      }
      return nodes;
    };
    steps.push_back({{"unit", unit.id}, {"motion", unit.motion}, {"inputs", side(unit.inputs)}, {"outputs", side(unit.outputs)}});
  }
  return {{"goal", object_json(goal.node)}, {"level", static_cast<int>(goal.level)},
          {"makes", object_json(universe.objects[tree.goal])}, {"strategy", tree.strategy}, {"steps", std::move(steps)},
          {"cost", tree.cost}, {"from_kitchen", tree.from_kitchen.size()}};
}

void run(const GlobalOptions& global, const TreeOptions& options) {
  const GoalTree found = retrieve_goal_tree(global.database_path(), options.goal);
  const Universe& universe = found.universe;
  const TaskTree& tree = found.tree;
  const Goal& goal = found.goal;
  if (options.json) print_json(tree_json(universe, goal, tree));
  else print_tree(std::cout, universe, found.kitchen_objects, found.default_kitchen, goal, tree);
  if (!options.out.empty()) {
    write_output_file(options.out, [&](std::ostream& out) { write_foon_json(out, recipe_of(universe, tree)); });
    if (!options.json) std::cout << "wrote " << options.out << "\n";
  }
  exit_without_teardown();
}

}  // namespace

void add_tree_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<TreeOptions>();
  CLI::App* command = app.add_subcommand("tree", "Retrieve the task tree that makes a goal from a kitchen");
  add_goal_tree_options(*command, options->goal)->required();
  command->add_option("--out", options->out, "Also write the tree as FOON JSON to this file");
  command->add_flag("--json", options->json, "Print the tree as one JSON object instead of text");
  command->callback([options, &global] { run(global, *options); });
}

}  // namespace foonkb::cli
