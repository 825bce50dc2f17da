// foonkb export: the universe, one recipe or one task tree as DOT, GraphML, FOON text, foonkb's FOON
// JSON, the reference's FOON JSON or PDDL; and the robot's planning problem in a kitchen as PDDL.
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
#include "exporters/pddl_exporter.h"
#include "importers/recipe_reader.h"
#include "planner/task/pddl.h"
#include "app/cli/command.h"
#include "app/cli/command_line.h"
#include "src/graph/unit_values.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

struct ExportOptions {
  std::string format, recipe, kind, tree, out;
  std::string environment, targets, library;  // --format pddl: the robot's problem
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

// PDDL is two files: with --out, a folder that gets domain.pddl and problem.pddl; else both texts
// on the standard output, the domain first.
void write_pddl(const std::string& out, const std::string& domain, const std::string& problem) {
  if (out.empty() || out == "-") {
    std::cout << domain << '\n' << problem;
    std::cout.flush();
    if (!std::cout) throw Error(ErrorKind::Failed, "writing to the standard output failed");
    return;
  }
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw Error(ErrorKind::Failed, "cannot create the folder: " + error.message(), Location{.file = out});
  StagedFiles files;
  files.write(std::filesystem::path(out) / "domain.pddl", domain);
  files.write(std::filesystem::path(out) / "problem.pddl", problem);
  files.commit();
}

void run_pddl(const GlobalOptions& global, const ExportOptions& options) {
  if (!options.environment.empty()) {
    if (options.targets.empty()) throw Error(ErrorKind::Usage, "--env needs --targets: the problem's scenes and their targets");
    const task::MotionLibrary library =
        task::MotionLibrary::load(options.library.empty() ? task::default_motion_library_path() : std::filesystem::path(options.library));
    const task::Environment environment = task::Environment::load(options.environment, library);
    const task::Targets targets = task::Targets::load(options.targets, library);
    const task::World world(library, environment);
    const task::PddlTask task = task::robot_pddl(world, targets);
    write_pddl(options.out, task.domain, task.problem);
    return;
  }
  if (options.recipe.empty() && options.tree.empty())
    throw Error(ErrorKind::Usage,
                "PDDL needs a goal: name a recipe (--recipe), a task tree (--tree) or a kitchen and its targets (--env, --targets)");
  const Selection selection = select(global, options);
  const std::string name =
      options.tree.empty() ? options.recipe : std::filesystem::path(options.tree).stem().string();
  const FoonPddl pddl = foon_pddl(*selection.recipe, name);
  write_pddl(options.out, pddl.domain, pddl.problem);
}

void run(const GlobalOptions& global, const ExportOptions& options) {
  if (options.format == "pddl") {
    run_pddl(global, options);
    exit_without_teardown();
  }
  if (!options.environment.empty() || !options.targets.empty() || !options.library.empty())
    throw Error(ErrorKind::Usage, "--env, --targets and --library go with --format pddl");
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
                      "dot, graphml, foon (FOON .txt), json (foonkb's FOON JSON), foon-json (the FOON reference's JSON) "
                      "or pddl (a domain and a problem)")
      ->required()
      ->check(CLI::IsMember({"dot", "graphml", "foon", "json", "foon-json", "pddl"}));
  CLI::Option* recipe = command->add_option("--recipe", options->recipe, "Export only this recipe (see foonkb recipes)");
  command->add_option("--kind", options->kind, "With --recipe: the source of this kind when several share the name")
      ->needs(recipe);
  command->add_option("--tree", options->tree, "Export the task tree in this file (written by foonkb tree --out)")
      ->excludes(recipe);
  CLI::Option* environment = command->add_option(
      "--env", options->environment, "With --format pddl: the robot's problem in this kitchen (environment JSON)");
  command->add_option("--targets", options->targets, "With --env: the scenes and their targets (targets JSON)")
      ->needs(environment);
  command->add_option("--library", options->library, "With --env: the motion library (default data/motion_library.json)")
      ->needs(environment);
  environment->excludes(recipe)->excludes("--tree");
  command->add_option("--out", options->out,
                      "Output file (default: standard output); for pddl a folder that gets domain.pddl and problem.pddl");
  command->callback([options, &global] { run(global, *options); });
}

}  // namespace foonkb::cli
