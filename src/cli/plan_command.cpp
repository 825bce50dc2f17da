// Placeholder until the plan command lands; it says so instead of pretending.
#include "src/cli/command.h"
#include "src/model/error.h"

namespace foonkb::cli {

void add_plan_command(CLI::App& app, const GlobalOptions&) {
  app.add_subcommand("plan", "(not implemented yet)")->callback([] {
    throw Error(ErrorKind::Failed, "the plan command is not implemented yet");
  });
}

}  // namespace foonkb::cli
