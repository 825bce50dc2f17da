// The README's example session runs as written: from the repository root, with the build's
// app/cli on the PATH and FOONKB_DB naming a new file, each "$ command" between the readme-example
// markers exits 0 and prints what the README shows. Times ("227.7 ms") and dates are compared as
// placeholders; a line "…" stands for lines left out.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

struct ExampleCommand {
  std::string command;
  std::vector<std::string> expected;  // lines, "…" for lines left out
};

std::vector<ExampleCommand> readme_session() {
  const std::string readme = read_file(source_file("README.md"));
  const size_t begin = readme.find("<!-- readme-example: begin -->");
  const size_t end = readme.find("<!-- readme-example: end -->");
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  std::istringstream lines(readme.substr(begin, end - begin));
  std::vector<ExampleCommand> session;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("$ ")) session.push_back({line.substr(2), {}});
    else if (!session.empty() && !line.starts_with("```")) session.back().expected.push_back(line);
  }
  return session;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A line with its times and dates as placeholders.
std::string comparable_line(const std::string& line) {
  static const std::regex date(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)");
  static const std::regex duration(R"(\d+(\.\d+)? ms)");
  return std::regex_replace(std::regex_replace(line, date, "<date>"), duration, "<duration>");
}

// The expected lines up to a "…" are the output's first lines, those after it its last ones.
void check_output(const std::vector<std::string>& expected, const std::vector<std::string>& actual) {
  size_t head = 0;
  while (head < expected.size() && expected[head] != "…") ++head;
  const size_t tail = head < expected.size() ? expected.size() - head - 1 : 0;
  if (head == expected.size()) CHECK(actual.size() == expected.size());
  REQUIRE(actual.size() >= head + tail);
  for (size_t i = 0; i < head; ++i) CHECK(comparable_line(actual[i]) == comparable_line(expected[i]));
  for (size_t i = 0; i < tail; ++i)
    CHECK(comparable_line(actual[actual.size() - tail + i]) == comparable_line(expected[head + 1 + i]));
}

}  // namespace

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
