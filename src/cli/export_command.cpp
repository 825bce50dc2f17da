// Placeholder until the export command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_export_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("export", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the export command is not implemented yet");
  });
}

}  // namespace foonkb::cli
