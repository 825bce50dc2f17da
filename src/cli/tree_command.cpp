// Placeholder until the tree command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_tree_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("tree", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the tree command is not implemented yet");
  });
}

}  // namespace foonkb::cli
