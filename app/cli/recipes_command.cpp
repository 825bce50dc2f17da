// foonkb recipes: one line per recipe (source): name, kind, units, and each goal object node as the
// arguments foonkb tree takes to name it (--goal LABEL --state S ...); --json for a JSON list.
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "src/store/store.h"

namespace foonkb::cli {

void add_recipes_command(CLI::App& app, const GlobalOptions& global) {
  auto as_json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("recipes", "List the recipes: name, kind, units, goal (tab-separated)");
  command->add_flag("--json", *as_json, "Print a JSON list of {id, name, kind, path, units, goals} instead of text");
  command->callback([&global, as_json] {
    Json list = Json::array();
    for (const RecipeSummary& recipe : Store::open(global.existing_database()).recipes()) {
      const std::vector<ObjectNode>& goals = recipe.goal_nodes;
      if (*as_json) {
        Json goal_list = Json::array();
        for (const ObjectNode& goal : goals) goal_list.push_back(object_json(goal));
        list.push_back({{"id", recipe.id}, {"name", recipe.name}, {"kind", recipe.kind}, {"path", recipe.path},
                        {"units", recipe.units}, {"goals", std::move(goal_list)}});
        continue;
      }
      std::cout << recipe.name << "\t" << recipe.kind << "\t" << recipe.units << " units\t";
      for (size_t i = 0; i < goals.size(); ++i) std::cout << (i ? "; " : "goal ") << goal_arguments(goals[i]);
      std::cout << "\n";
    }
    if (*as_json) print_json(list);
  });
}

}  // namespace foonkb::cli
