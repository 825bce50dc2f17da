// foonkb: the FOON knowledge base and robot cooking planner. The knowledge-base commands run
// here; a helper command (command.h) runs in its own executable, which this one executes.
#include "app/cli/command_line.h"

int main(int argc, char** argv) {
  using namespace foonkb::cli;
  if (const HelperCommand* helper = requested_helper(argc, argv)) return run_helper(*helper, argv);
  // A helper command is listed in the help at its place; it never runs here.
  const auto list_helper = [](CLI::App& app, std::string_view name) { app.add_subcommand(std::string(name), helper_summary(name)); };
  return run_command_line(argc, argv, [&](CLI::App& app, const GlobalOptions& options) {
    add_import_command(app, options);
    add_stats_command(app, options);
    add_recipes_command(app, options);
    add_plans_command(app, options);
    add_show_command(app, options);
    add_search_command(app, options);
    add_tree_command(app, options);
    add_export_command(app, options);
    add_view_command(app, options);
    list_helper(app, "plan");
    add_validate_command(app, options);
    add_db_command(app, options);
    list_helper(app, "ingest");
    list_helper(app, "motion");
    list_helper(app, "robot");
    list_helper(app, "kitchen");
    list_helper(app, "cook");
    list_helper(app, "experiment");
  });
}
