// Running commands from tests as a user runs them, the foonkb binary of this build above all, and
// looking at what they print.
#pragma once

#include <filesystem>
#include <string>

namespace foonkb::test {

struct CommandResult {
  int exit_code = -1;  // -1 when the command did not exit normally
  std::string output;  // stdout and stderr together
};

// The foonkb binary of this build.
std::filesystem::path foonkb_binary();

// Runs `command` with /bin/sh.
CommandResult run_shell(const std::string& command);

// Runs the foonkb binary with `arguments` (shell words) in `folder`, FOONKB_DB set to `database`.
CommandResult run_foonkb(const std::filesystem::path& folder, const std::string& arguments,
                         const std::string& database = "");

// `text` as one single-quoted shell word (it must hold no single quote).
std::string quoted(const std::string& text);

bool contains(const std::string& text, const std::string& part);

}  // namespace foonkb::test
