// Placeholder until the recipes command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_recipes_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("recipes", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the recipes command is not implemented yet");
  });
}

}  // namespace foonkb::cli
