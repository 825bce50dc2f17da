// The command-line layer: one file per command, each adding its subcommand to the CLI11 app.
// A command's action throws foonkb::Error on failure; main() maps the error kind to the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

namespace foonkb::cli {

// Options shared by every command.
struct GlobalOptions {
  std::string database;  // --db, else $FOONKB_DB, else foonkb.db in the working directory
  std::filesystem::path database_path() const;
};

void add_import_command(CLI::App& app, const GlobalOptions& options);
void add_stats_command(CLI::App& app, const GlobalOptions& options);
void add_recipes_command(CLI::App& app, const GlobalOptions& options);
void add_show_command(CLI::App& app, const GlobalOptions& options);
void add_search_command(CLI::App& app, const GlobalOptions& options);
void add_tree_command(CLI::App& app, const GlobalOptions& options);
void add_export_command(CLI::App& app, const GlobalOptions& options);
void add_plan_command(CLI::App& app, const GlobalOptions& options);
void add_validate_command(CLI::App& app, const GlobalOptions& options);
void add_ingest_command(CLI::App& app, const GlobalOptions& options);
void add_motion_command(CLI::App& app, const GlobalOptions& options);

}  // namespace foonkb::cli
