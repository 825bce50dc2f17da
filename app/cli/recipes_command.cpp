// foonkb recipes: one line per recipe (source): name, kind, units, goal object nodes.
#include <iostream>

#include "app/cli/command.h"
#include "src/store/store.h"

namespace foonkb::cli {

void add_recipes_command(CLI::App& app, const GlobalOptions& global) {
  CLI::App* command = app.add_subcommand("recipes", "List the recipes: name, kind, units, goal (tab-separated)");
  command->callback([&global] {
    for (const RecipeSummary& recipe : Store::open(global.database_path()).recipes()) {
      std::cout << recipe.name << "\t" << recipe.kind << "\t" << recipe.units << " units\t";
      for (size_t i = 0; i < recipe.goals.size(); ++i) std::cout << (i ? "; " : "goal ") << recipe.goals[i];
      std::cout << "\n";
    }
  });
}

}  // namespace foonkb::cli
