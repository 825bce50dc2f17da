// Placeholder until the search command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_search_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("search", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the search command is not implemented yet");
  });
}

}  // namespace foonkb::cli
