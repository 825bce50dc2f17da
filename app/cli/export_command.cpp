// foonkb export: the universe, one recipe or one task tree as DOT, GraphML, FOON text or FOON JSON.
#include <iostream>
#include <memory>

#include "exporters/dot_exporter.h"
#include "exporters/foon_json_exporter.h"
#include "exporters/foon_text_exporter.h"
#include "exporters/graphml_exporter.h"
#include "exporters/output_file.h"
#include "importers/recipe_reader.h"
#include "app/cli/command.h"
#include "app/cli/command_line.h"
#include "src/graph/unit_values.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

struct ExportOptions {
  std::string format, recipe, tree, out;
};

// What is exported, in the shape each writer reads: graph formats take a Universe, FOON formats a Recipe.
struct Selection {
  std::string title;
  std::optional<Universe> universe;
  std::optional<Recipe> recipe;
};

Selection select(const GlobalOptions& global, const ExportOptions& options) {
  if (!options.tree.empty()) {
    Recipe tree = read_recipe_file(options.tree).recipe;
    return {options.tree, std::nullopt, std::move(tree)};
  }
  const std::filesystem::path database = global.database_path();
  if (!std::filesystem::exists(database))
    throw Error(ErrorKind::NotFound, "no knowledge base here (run foonkb import first)",
                Location{.file = database.string()});
  Store store = Store::open(database);
  if (options.recipe.empty()) return {"universe", store.universe(), std::nullopt};
  std::optional<Recipe> recipe = store.recipe(options.recipe);
  if (!recipe) throw Error(ErrorKind::NotFound, "no recipe named \"" + options.recipe + "\" (see foonkb recipes)");
  return {options.recipe, std::nullopt, std::move(recipe)};
}

void write(std::ostream& out, const std::string& format, const Selection& selection) {
  if (format == "dot" || format == "graphml") {
    std::optional<Universe> converted;
    if (!selection.universe) converted = universe_of(*selection.recipe);
    const Universe& universe = selection.universe ? *selection.universe : *converted;
    if (format == "dot") write_dot(out, universe, selection.title);
    else write_graphml(out, universe);
    return;
  }
  std::optional<Recipe> converted;
  if (!selection.recipe) converted = recipe_of(*selection.universe);
  const Recipe& recipe = selection.recipe ? *selection.recipe : *converted;
  if (format == "foon") write_foon_text(out, recipe);
  else write_foon_json(out, recipe);
}

void run(const GlobalOptions& global, const ExportOptions& options) {
  const Selection selection = select(global, options);
  if (options.out.empty() || options.out == "-") {
    write(std::cout, options.format, selection);
    std::cout.flush();
    if (!std::cout) throw Error(ErrorKind::Failed, "writing to the standard output failed");
  } else {
    write_output_file(options.out, [&](std::ostream& out) { write(out, options.format, selection); });
  }
  exit_without_teardown();
}

}  // namespace

void add_export_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand("export", "Export the universe, one recipe or one task tree");
  command->add_option("--format", options->format, "dot, graphml, foon (FOON .txt) or json (FOON JSON)")
      ->required()
      ->check(CLI::IsMember({"dot", "graphml", "foon", "json"}));
  CLI::Option* recipe = command->add_option("--recipe", options->recipe, "Export only this recipe (see foonkb recipes)");
  command->add_option("--tree", options->tree, "Export the task tree in this file (written by foonkb tree --out)")
      ->excludes(recipe);
  command->add_option("--out", options->out, "Output file (default: standard output)");
  command->callback([options, &global] { run(global, *options); });
}

}  // namespace foonkb::cli
