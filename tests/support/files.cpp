#include "tests/support/files.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace foonkb::test {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream input(file, std::ios::binary);
  if (!input) throw std::runtime_error("cannot read " + file.string());
  std::stringstream bytes;
  bytes << input.rdbuf();
  return bytes.str();
}

nlohmann::json read_json(const std::filesystem::path& file) { return nlohmann::json::parse(read_file(file)); }

std::filesystem::path write_file(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream output(file, std::ios::binary);
  output << bytes;
  if (!output) throw std::runtime_error("cannot write " + file.string());
  return file;
}

}  // namespace foonkb::test
