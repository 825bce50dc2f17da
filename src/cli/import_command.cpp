// Placeholder until the import command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_import_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("import", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the import command is not implemented yet");
  });
}

}  // namespace foonkb::cli
