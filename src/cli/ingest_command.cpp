// Placeholder until the ingest command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_ingest_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("ingest", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the ingest command is not implemented yet");
  });
}

}  // namespace foonkb::cli
