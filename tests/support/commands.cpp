#include "tests/support/commands.h"

#include <sys/wait.h>

#include <cstdio>

namespace foonkb::test {

std::filesystem::path foonkb_binary() { return FOONKB_BINARY; }

CommandResult run_shell(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen(("( " + command + " ) 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (const size_t read = fread(buffer, 1, sizeof buffer, pipe)) result.output.append(buffer, read);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

CommandResult run_foonkb(const std::filesystem::path& folder, const std::string& arguments, const std::string& database) {
  return run_shell("cd " + quoted(folder.string()) + " && FOONKB_DB=" + quoted(database) + " " +
                   quoted(foonkb_binary().string()) + " " + arguments);
}

std::string quoted(const std::string& text) { return "'" + text + "'"; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace foonkb::test
