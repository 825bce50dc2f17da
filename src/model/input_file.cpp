#include "src/model/input_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "src/model/error.h"

namespace foonkb {

std::string read_file(const std::filesystem::path& path, std::string_view what) {
  const Location file{.file = path.string()};
  const std::string cannot = "cannot read the " + std::string(what);
  std::error_code ignored;
  // Opening a folder succeeds on POSIX; only reading it fails, so say so first.
  if (std::filesystem::is_directory(path, ignored)) throw Error(ErrorKind::NotFound, cannot + ": it is a folder", file);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::NotFound, cannot + ": " + std::strerror(errno), file);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw Error(ErrorKind::Failed, cannot + ": " + std::strerror(errno), file);
  return std::move(bytes).str();
}

nlohmann::json parse_json(std::string_view text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    // error.byte is 1-based: the lines before the offending byte.
    const size_t end = std::min(error.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + (end > 0 ? end - 1 : 0), '\n'));
    std::string reason = error.what();
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ...": keep from "parse error".
    if (const size_t bracket = reason.find("] "); bracket != std::string::npos) reason.erase(0, bracket + 2);
    throw Error(ErrorKind::BadInput, "not valid JSON: " + reason, Location{.file = file, .line = line});
  } catch (const nlohmann::json::out_of_range& error) {
    // A number too large for a double (1e400): no value can use it.
    throw Error(ErrorKind::BadInput, std::string("not a finite number: ") + error.what(), Location{.file = file});
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path, std::string_view what) {
  return parse_json(read_file(path, what), path.string());
}

}  // namespace foonkb
