// Placeholder until the validate command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_validate_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("validate", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the validate command is not implemented yet");
  });
}

}  // namespace foonkb::cli
