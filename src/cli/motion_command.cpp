// Placeholder until the motion command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_motion_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("motion", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the motion command is not implemented yet");
  });
}

}  // namespace foonkb::cli
