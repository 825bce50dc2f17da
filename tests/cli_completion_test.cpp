// The bash completion and the man page the build writes beside the binary from the command
// definitions: every command and its options complete, helpers' options included, and the man page
// names every command of --help with its options.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "tests/support/commands.h"
#include "tests/support/files.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// What the completion offers for the words typed so far (the last one being completed).
std::string completions(const std::string& words) {
  const std::filesystem::path script = foonkb_binary().parent_path() / "foonkb.bash";
  const CommandResult result = run_shell("bash -c " + quoted("source " + script.string() + " && COMP_WORDS=(" + words +
                                                             ") && COMP_CWORD=$((${#COMP_WORDS[@]} - 1)) && _foonkb && "
                                                             "echo \"${COMPREPLY[*]}\""));
  INFO(words << "\n" << result.output);
  REQUIRE(result.exit_code == 0);
  return " " + result.output.substr(0, result.output.find('\n')) + " ";
}

}  // namespace

TEST_CASE("bash completion: commands, their options and the helpers' options") {
  CHECK(contains(completions("foonkb ex"), " export "));
  CHECK(contains(completions("foonkb \"\""), " import "));
  CHECK(contains(completions("foonkb \"\""), " cook "));
  CHECK(contains(completions("foonkb export --f"), " --format "));
  CHECK(contains(completions("foonkb --db kb.db tree --"), " --goal "));
  CHECK(contains(completions("foonkb plan --e"), " --env "));
  CHECK(contains(completions("foonkb motion --per"), " --per-arm "));
  CHECK(contains(completions("foonkb show \"\""), " recipe "));
  CHECK(!contains(completions("foonkb export --f"), " --goal "));
}

TEST_CASE("the man page names every command with its options") {
  const std::filesystem::path page = foonkb_binary().parent_path() / "foonkb.1";
  const std::string text = read_file(page);
  CHECK(text.starts_with(".TH FOONKB 1"));
  for (const char* command : {"import", "stats", "recipes", "plans", "show", "search", "tree", "export", "plan",
                              "validate", "ingest", "motion", "robot", "kitchen", "cook"})
    CHECK(contains(text, std::string(".SS ") + command + "\n"));
  CHECK(contains(text, "\\-\\-format"));
  CHECK(contains(text, "\\-\\-per\\-arm"));
  CHECK(contains(text, ".B show recipe"));
  const CommandResult rendered = run_shell("command -v groff >/dev/null || exit 77; groff -man -Tutf8 -ww -z " +
                                           quoted(page.string()) + " 2>&1");
  INFO(rendered.output);
  if (rendered.exit_code != 77) {
    CHECK(rendered.exit_code == 0);
    CHECK(rendered.output.empty());
  }
}

TEST_CASE("bash completion: an option's value from its choices, file names for the other values") {
  CHECK(completions("foonkb export --format \"\"") == " dot graphml foon json foon-json pddl ");
  CHECK(completions("foonkb export --format g") == " graphml ");
  CHECK(completions("foonkb tree --strategy \"\"") == " greedy optimal ");
  CHECK(completions("foonkb tree --level \"\"") == " 2 3 ");
  CHECK(contains(completions("foonkb plan --llm-mode \"\""), " scene "));
  // A value without choices (a file, a name) offers no words, so bash completes file names.
  CHECK(completions("foonkb view --out \"\"") == "  ");
  CHECK(completions("foonkb --db \"\"") == "  ");
  CHECK(completions("foonkb export --tree \"\"") == "  ");
}
