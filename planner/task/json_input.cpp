#include "planner/task/json_input.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "src/model/error.h"
#include "src/model/json_schema.h"

namespace foonkb::task {
namespace schemas {
const std::map<std::string, std::string_view, std::less<>>& embedded_texts();
}

std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw Error(ErrorKind::NotFound, "cannot open file", Location{file.string()});
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

nlohmann::json parse_json(std::string_view text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    size_t end = std::min(error.byte, text.size());
    int line = 1;
    for (size_t i = 0; i + 1 < end; ++i) line += text[i] == '\n';
    std::string message = error.what();
    // nlohmann's text starts with "[json.exception.parse_error.101] parse error at line..": keep the reason.
    if (auto colon = message.find(": "); colon != std::string::npos) message = message.substr(colon + 2);
    throw Error(ErrorKind::BadInput, "not valid JSON: " + message, Location{file, line});
  }
}

void check_schema(const nlohmann::json& document, std::string_view schema, const std::string& file) {
  // Compiled once per schema; the map is filled on first use and never changes after.
  static const std::map<std::string, JsonSchema, std::less<>> compiled = [] {
    std::map<std::string, JsonSchema, std::less<>> result;
    for (const auto& [name, text] : schemas::embedded_texts())
      result.emplace(name, JsonSchema(nlohmann::json::parse(text), "data/schemas/" + name + ".schema.json"));
    return result;
  }();
  auto found = compiled.find(schema);
  if (found == compiled.end())
    throw Error(ErrorKind::Failed, "no built-in schema named " + std::string(schema));
  found->second.require_valid(document, file);
}

std::string json_path(std::string_view base, std::string_view key) {
  std::string path(base);
  path += '/';
  for (char c : key) {
    if (c == '~') path += "~0";
    else if (c == '/') path += "~1";
    else path += c;
  }
  return path;
}

std::string json_path(std::string_view base, size_t index) {
  return std::string(base) + "/" + std::to_string(index);
}

std::filesystem::path default_data_file(std::string_view name) {
  if (const char* data = std::getenv("FOONKB_DATA_DIR"); data && *data) return std::filesystem::path(data) / name;
  return std::filesystem::path(FOONKB_DATA_DIR_DEFAULT) / name;
}

void fail(const std::string& file, const std::string& path, const std::string& message) {
  throw Error(ErrorKind::BadInput, message, Location{file, 0, path});
}

}  // namespace foonkb::task
