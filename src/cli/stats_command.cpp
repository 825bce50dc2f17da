// Placeholder until the stats command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_stats_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("stats", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the stats command is not implemented yet");
  });
}

}  // namespace foonkb::cli
