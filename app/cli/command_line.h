// The command line every foonkb executable shares: the global options, the commands the
// executable registers, and the exit code of each error kind (1 usage, 2 bad input, 3 not found).
#pragma once

#include <functional>

#include "app/cli/command.h"
#include "src/store/store.h"

namespace foonkb::cli {

using CommandRegistration = std::function<void(CLI::App& app, const GlobalOptions& options)>;

// Parses argv with the commands `add_commands` registers, runs the chosen one and returns the
// process's exit code.
int run_command_line(int argc, char** argv, const CommandRegistration& add_commands);

// Ends the process with exit code 0 once a command has written its output, without destroying
// what it built: a loaded universe is a hundred thousand allocations whose one-by-one teardown
// costs a tenth of a short command, and the system frees the memory at once. Only for a command
// that has released every file and database it opened.
[[noreturn]] void exit_without_teardown();

// The recipe `name` (of `kind` when not empty), Error(NotFound) when there is none; when several
// sources carry the name, a warning on the standard error lists their kinds and says which one
// this is and how to choose another (--kind).
Recipe chosen_recipe(Store& store, const std::string& name, const std::string& kind);

// "merged: 3 new units, 5 new object nodes" or "merged: already known, nothing added".
std::string merged_line(const MergeReport& merged);

// The helper command argv names (its first argument that is not a global option), or nullptr.
const HelperCommand* requested_helper(int argc, char** argv);

// Replaces the process with foonkb-<name> from foonkb's own folder, passing argv unchanged.
// Returns only on failure, with the exit code after printing why.
int run_helper(const HelperCommand& helper, char** argv);

}  // namespace foonkb::cli
