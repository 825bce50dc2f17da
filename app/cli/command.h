// The command-line layer: one file per command, each adding its subcommand to the CLI11 app.
// A command's action throws foonkb::Error on failure; run_command_line() maps the error kind to
// the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <string_view>

namespace foonkb::cli {

// Options shared by every command.
struct GlobalOptions {
  std::string database;  // --db, else $FOONKB_DB, else foonkb.db in the working directory
  std::filesystem::path database_path() const;
  // database_path() for a command that only reads: Error(NotFound) naming the path when there is no
  // file, so that a mistyped path never becomes a new empty database.
  std::filesystem::path existing_database() const;
};

void add_import_command(CLI::App& app, const GlobalOptions& options);
void add_stats_command(CLI::App& app, const GlobalOptions& options);
void add_recipes_command(CLI::App& app, const GlobalOptions& options);
void add_plans_command(CLI::App& app, const GlobalOptions& options);
void add_show_command(CLI::App& app, const GlobalOptions& options);
void add_search_command(CLI::App& app, const GlobalOptions& options);
void add_tree_command(CLI::App& app, const GlobalOptions& options);
void add_export_command(CLI::App& app, const GlobalOptions& options);
void add_view_command(CLI::App& app, const GlobalOptions& options);
void add_plan_command(CLI::App& app, const GlobalOptions& options);
void add_validate_command(CLI::App& app, const GlobalOptions& options);
void add_db_command(CLI::App& app, const GlobalOptions& options);
void add_ingest_command(CLI::App& app, const GlobalOptions& options);
void add_motion_command(CLI::App& app, const GlobalOptions& options);
void add_cook_command(CLI::App& app, const GlobalOptions& options);
void add_kitchen_command(CLI::App& app, const GlobalOptions& options);
void add_robot_command(CLI::App& app, const GlobalOptions& options);
void add_experiment_command(CLI::App& app, const GlobalOptions& options);

// A command that needs the video, motion or LLM stack runs in its own executable beside foonkb,
// foonkb-<name>, which foonkb executes git-style: those libraries load only when it runs.
// foonkb lists it in its help with this summary; the helper gives its subcommand the same one.
struct HelperCommand {
  std::string_view name;
  std::string_view summary;
};
inline constexpr HelperCommand helper_commands[] = {
    {"plan", "Plan a recipe's targets (a file or a stored recipe's) in a kitchen, check it, write and merge it"},
    {"ingest", "Turn a subtitled cooking video into targets, a validated robot plan and new knowledge"},
    {"kitchen", "Lay out a robot kitchen for a dish: its task tree's leaf objects in the storage regions"},
    {"cook", "Cook a dish of the universe in a kitchen: tree, grounding, robot plan and human steps, merged"},
    {"motion", "Plan the arm motions of a task plan (a file or a stored recipe's; FCL collision model, RRT-Connect, straight lines) and write trajectories"},
    {"robot", "Write the robot model the motion planner uses as URDF, for RViz and MoveIt"},
    {"experiment", "The paper's experiment: recipes planned by the LLM alone, the LLM with FOON feedback and the offline planner, as a table"},
};
// The summary of a helper command; `name` must be one of helper_commands.
std::string helper_summary(std::string_view name);

// --llm-mode recipe|scene: one LLM planning conversation for the whole recipe (the default), or one
// per scene (the paper's per-scene mode).
void add_llm_mode_option(CLI::App& command, std::string& mode);

}  // namespace foonkb::cli
