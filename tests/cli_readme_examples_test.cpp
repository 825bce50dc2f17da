// The README's example session runs as written: from the repository root, with the build's
// app/cli on the PATH and FOONKB_DB naming a new file, each "$ command" between the readme-example
// markers exits 0 and prints what the README shows. Times ("227.7 ms") and dates are compared as
// placeholders; a line "…" stands for lines left out.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/commands.h"
#include "tests/support/project_files.h"
#include "tests/support/readme_session.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;

TEST_CASE("the README's example session runs as written from the repository root") {
  const std::vector<ExampleCommand> session = readme_session();
  REQUIRE(session.size() > 3);
  const std::filesystem::path database = scratch_folder("readme_examples") / "kb.db";
  const std::string environment = "cd " + quoted(source_file("").string()) + " && PATH=" +
                                  quoted(foonkb_binary().parent_path().string()) + ":\"$PATH\" FOONKB_DB=" +
                                  quoted(database.string()) + " ";
  for (const ExampleCommand& example : session) {
    const CommandResult result = run_shell(environment + "sh -c " + quoted(example.command) + " 2>&1");
    INFO("$ " << example.command << "\n" << result.output);
    REQUIRE(result.exit_code == 0);
    check_output(example.expected, lines_of(result.output));
  }
}
