// foonkb export: the universe, one recipe or one task tree as DOT, GraphML, FOON text, foonkb's FOON
// JSON or the reference's FOON JSON.
#include <iostream>
#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>

#include "exporters/dot_exporter.h"
#include "exporters/foon_api_json_exporter.h"
#include "exporters/foon_ids.h"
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
  std::string format, recipe, kind, tree, out;
};

// What is exported, in the shape each writer reads: graph formats take a Universe, FOON formats a
// Recipe. The universe as a Recipe carries each unit's first occurrence and every source's links.
struct Selection {
  std::string title;
  std::optional<Universe> universe;
  std::optional<Recipe> recipe;
  NextFoonIds next_ids;  // the knowledge base's first free dataset ids
};

bool writes_foon(const std::string& format) { return format == "foon" || format == "json" || format == "foon-json"; }

Recipe universe_recipe(Store& store, const Universe& universe) {
  Recipe recipe = recipe_of(universe);
  const auto spans = store.first_spans();
  for (size_t i = 0; i < recipe.units.size(); ++i)
    if (auto span = spans.find(universe.units[i].id); span != spans.end()) recipe.units[i].span = span->second;
  nlohmann::json links = nlohmann::json::array();
  for (const SourceRecord& record : store.sources())
    for (const std::string& link : source_links(record.source))
      if (std::find(links.begin(), links.end(), link) == links.end()) links.push_back(link);
  if (!links.empty()) recipe.source.details_json = nlohmann::json{{"sources", links}}.dump();
  return recipe;
}

Selection select(const GlobalOptions& global, const ExportOptions& options) {
  const std::filesystem::path database = global.database_path();
  if (!options.tree.empty()) {
    Selection selection{options.tree, std::nullopt, read_recipe_file(options.tree).recipe};
    if (Store::exists(database)) selection.next_ids = Store::open(database).next_foon_ids();
    return selection;
  }
  if (!Store::exists(database))
    throw Error(ErrorKind::NotFound, "no knowledge base here (run foonkb import first)",
                Location{.file = database.string()});
  Store store = Store::open(database);
  const NextFoonIds next = store.next_foon_ids();
  if (options.recipe.empty()) {
    Universe universe = store.universe();
    if (!writes_foon(options.format)) return {"universe", std::move(universe), std::nullopt, next};
    return {"universe", std::nullopt, universe_recipe(store, universe), next};
  }
  return {options.recipe, std::nullopt, chosen_recipe(store, options.recipe, options.kind), next};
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
  const Recipe& recipe = *selection.recipe;
  if (format == "foon") write_foon_text(out, recipe, selection.next_ids);
  else if (format == "foon-json") write_foon_api_json(out, recipe, selection.next_ids);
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
  command->add_option("--format", options->format,
                      "dot, graphml, foon (FOON .txt), json (foonkb's FOON JSON) or foon-json (the FOON reference's JSON)")
      ->required()
      ->check(CLI::IsMember({"dot", "graphml", "foon", "json", "foon-json"}));
  CLI::Option* recipe = command->add_option("--recipe", options->recipe, "Export only this recipe (see foonkb recipes)");
  command->add_option("--kind", options->kind, "With --recipe: the source of this kind when several share the name")
      ->needs(recipe);
  command->add_option("--tree", options->tree, "Export the task tree in this file (written by foonkb tree --out)")
      ->excludes(recipe);
  command->add_option("--out", options->out, "Output file (default: standard output)");
  command->callback([options, &global] { run(global, *options); });
}

}  // namespace foonkb::cli
