#include "tests/support/readme_session.h"

#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

#include "tests/support/files.h"
#include "tests/support/project_files.h"

namespace foonkb::test {
namespace {

// A line with its times and dates as placeholders.
std::string comparable_line(const std::string& line) {
  static const std::regex date(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)");
  static const std::regex duration(R"(\d+(\.\d+)? ms)");
  return std::regex_replace(std::regex_replace(line, date, "<date>"), duration, "<duration>");
}

}  // namespace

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

}  // namespace foonkb::test
