// The README's example session (the commands between its readme-example markers and what each
// prints), and the comparison of a command's output with what the README shows: times ("227.7 ms")
// and dates as placeholders, a line "…" standing for lines left out.
#pragma once

#include <string>
#include <vector>

namespace foonkb::test {

struct ExampleCommand {
  std::string command;
  std::vector<std::string> expected;  // lines, "…" for lines left out
};

std::vector<ExampleCommand> readme_session();

std::vector<std::string> lines_of(const std::string& text);

// Checks (Catch2 CHECK) that `actual` is what `expected` shows: its first lines up to a "…", its
// last ones after it.
void check_output(const std::vector<std::string>& expected, const std::vector<std::string>& actual);

}  // namespace foonkb::test
