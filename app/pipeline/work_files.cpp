#include "app/pipeline/work_files.h"

#include <array>
#include <chrono>
#include <ctime>
#include <fstream>

#include "exporters/output_file.h"
#include "src/model/content_hash.h"
#include "src/model/error.h"

namespace foonkb::pipeline {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  write_output_file(path, [&](std::ostream& out) { out << text; });
}

std::string file_content_hash(const std::filesystem::path& path) {
  std::ifstream input(path, std::ios::binary);
  if (!input) throw Error(ErrorKind::NotFound, "cannot read the file", {path.string()});
  ContentHasher hasher;
  std::array<char, 1 << 16> buffer;
  while (input.read(buffer.data(), buffer.size()) || input.gcount() > 0)
    hasher.update(std::string_view(buffer.data(), static_cast<size_t>(input.gcount())));
  return hasher.text();
}

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm parts{};
  gmtime_r(&now, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

}  // namespace foonkb::pipeline
