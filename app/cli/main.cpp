// foonkb: the FOON knowledge base and robot cooking planner.
#include <cstdlib>
#include <iostream>

#include "app/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

std::filesystem::path GlobalOptions::database_path() const {
  if (!database.empty()) return database;
  if (const char* from_environment = std::getenv("FOONKB_DB"); from_environment && *from_environment)
    return from_environment;
  return "foonkb.db";
}

}  // namespace foonkb::cli

int main(int argc, char** argv) {
  using namespace foonkb;
  CLI::App app{"foonkb: a FOON knowledge base and task/motion planner for robot cooking"};
  app.require_subcommand(1);
  cli::GlobalOptions options;
  app.add_option("--db", options.database, "SQLite knowledge base (default $FOONKB_DB or ./foonkb.db)");

  cli::add_import_command(app, options);
  cli::add_stats_command(app, options);
  cli::add_recipes_command(app, options);
  cli::add_show_command(app, options);
  cli::add_search_command(app, options);
  cli::add_tree_command(app, options);
  cli::add_export_command(app, options);
  cli::add_plan_command(app, options);
  cli::add_validate_command(app, options);
  cli::add_ingest_command(app, options);
  cli::add_motion_command(app, options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : static_cast<int>(ErrorKind::Usage);
  } catch (const Error& error) {
    std::cerr << "foonkb: " << error.what() << "\n";
    return static_cast<int>(error.kind());
  } catch (const std::exception& error) {
    std::cerr << "foonkb: " << error.what() << "\n";
    return static_cast<int>(ErrorKind::Failed);
  }
  return 0;
}
