#include "app/cli/goal_tree.h"

#include <iostream>
#include <memory>

#include "src/graph/available_objects.h"
#include "src/graph/retrieval.h"
#include "src/graph/state_syntax.h"
#include "src/graph/universe_graph.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {

CLI::Option* add_goal_tree_options(CLI::App& command, GoalTreeOptions& options) {
  CLI::Option* goal = command.add_option("--goal", options.goal, "Object label of the goal, e.g. sandwich");
  command.add_option("--state", options.states,
                     "A state the goal must have, e.g. \"contains{peanut butter,jelly}\" or \"on[plate]\" (repeatable)");
  command.add_option("--kitchen", options.kitchen,
                     "JSON file of available object nodes (default: every recipe's starting items)");
  command.add_option("--strategy", options.strategy, "greedy (original FOON retrieval) or optimal (least cost)")
      ->check(CLI::IsMember({"greedy", "optimal"}))
      ->capture_default_str();
  command.add_option("--costs", options.costs, "JSON file of per-motion unit costs (default: 1 per unit)");
  command.add_option("--level", options.level, "Reference level the goal is matched at: 2 (state labels) or 3 (full)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  return goal;
}

GoalTree retrieve_goal_tree(const std::filesystem::path& database, const GoalTreeOptions& options) {
  const Goal goal = parse_goal(options.goal, options.states, options.level);
  const std::unique_ptr<RetrievalStrategy> strategy = make_retrieval_strategy(options.strategy);
  const UnitCosts costs = options.costs.empty() ? UnitCosts() : UnitCosts::read_file(options.costs);
  std::vector<ObjectNode> items;
  if (!options.kitchen.empty()) items = read_kitchen_file(options.kitchen);

  if (!Store::exists(database))
    throw Error(ErrorKind::NotFound, "no knowledge base here (run foonkb import first)",
                Location{.file = database.string()});
  GoalTree result{Store::open(database).universe(), goal, {}, 0, options.kitchen.empty()};
  const UniverseGraph graph(result.universe);
  const AvailableObjects kitchen =
      options.kitchen.empty() ? AvailableObjects::recipe_starts(graph) : AvailableObjects(graph, items);
  for (const ObjectNode& unknown : kitchen.unknown())
    std::cerr << "foonkb: " << options.kitchen << ": no object node \"" << object_text(unknown)
              << "\" in the universe; ignored\n";
  result.tree = retrieve_task_tree(graph, kitchen, costs, goal, *strategy);
  result.tree.units = in_cooking_order(result.universe, kitchen, result.tree.units);
  result.kitchen_objects = kitchen.objects().size();
  return result;
}

}  // namespace foonkb::cli
