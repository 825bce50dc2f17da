// Placeholder until the show command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_show_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("show", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the show command is not implemented yet");
  });
}

}  // namespace foonkb::cli
