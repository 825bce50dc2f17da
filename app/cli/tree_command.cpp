// foonkb tree: the task tree that makes a goal from what a kitchen has.
#include <iostream>
#include <memory>

#include "exporters/foon_json_exporter.h"
#include "exporters/output_file.h"
#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/command_line.h"
#include "src/graph/retrieval.h"
#include "src/graph/state_syntax.h"
#include "src/graph/unit_values.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

struct TreeOptions {
  std::string goal;
  std::vector<std::string> states;
  std::string kitchen, costs, strategy = "optimal", out;
  int level = 3;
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

void print_tree(std::ostream& out, const Universe& universe, const AvailableObjects& kitchen, bool default_kitchen,
                const Goal& goal, const TaskTree& tree) {
  out << "goal: " << object_text(goal.node) << " (level " << static_cast<int>(goal.level) << ")\n"
      << "makes: " << object_text(universe.objects[tree.goal]) << "\n"
      << "strategy: " << tree.strategy << ", kitchen: " << (default_kitchen ? "the recipes' starting items, " : "")
      << kitchen.objects().size() << " object nodes\n";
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
  const Goal goal = parse_goal(options.goal, options.states, options.level);
  const std::unique_ptr<RetrievalStrategy> strategy = make_retrieval_strategy(options.strategy);
  const UnitCosts costs = options.costs.empty() ? UnitCosts() : UnitCosts::read_file(options.costs);
  std::vector<ObjectNode> items;
  if (!options.kitchen.empty()) items = read_kitchen_file(options.kitchen);

  const std::filesystem::path database = global.database_path();
  if (!Store::exists(database))
    throw Error(ErrorKind::NotFound, "no knowledge base here (run foonkb import first)",
                Location{.file = database.string()});
  const Universe universe = Store::open(database).universe();
  const UniverseGraph graph(universe);
  const AvailableObjects kitchen = options.kitchen.empty() ? AvailableObjects::recipe_starts(graph) : AvailableObjects(graph, items);
  for (const ObjectNode& unknown : kitchen.unknown())
    std::cerr << "foonkb: " << options.kitchen << ": no object node \"" << object_text(unknown)
              << "\" in the universe; ignored\n";

  TaskTree tree = retrieve_task_tree(graph, kitchen, costs, goal, *strategy);
  tree.units = in_cooking_order(universe, kitchen, tree.units);
  if (options.json) print_json(tree_json(universe, goal, tree));
  else print_tree(std::cout, universe, kitchen, options.kitchen.empty(), goal, tree);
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
  command->add_option("--goal", options->goal, "Object label of the goal, e.g. sandwich")->required();
  command->add_option("--state", options->states,
                      "A state the goal must have, e.g. \"contains{peanut butter,jelly}\" or \"on[plate]\" (repeatable)");
  command->add_option("--kitchen", options->kitchen,
                      "JSON file of available object nodes (default: every recipe's starting items)");
  command->add_option("--strategy", options->strategy, "greedy (original FOON retrieval) or optimal (least cost)")
      ->check(CLI::IsMember({"greedy", "optimal"}))
      ->capture_default_str();
  command->add_option("--costs", options->costs, "JSON file of per-motion unit costs (default: 1 per unit)");
  command->add_option("--level", options->level, "Reference level the goal is matched at: 2 (state labels) or 3 (full)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  command->add_option("--out", options->out, "Also write the tree as FOON JSON to this file");
  command->add_flag("--json", options->json, "Print the tree as one JSON object instead of text");
  command->callback([options, &global] { run(global, *options); });
}

}  // namespace foonkb::cli
