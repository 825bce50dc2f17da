#include "planner/task/json_input.h"

#include "src/model/error.h"
#include "src/model/json_schema.h"

namespace foonkb::task {

void check_schema(const nlohmann::json& document, const EmbeddedText& schema, const std::string& file) {
  JsonSchema::embedded(schema).require_valid(document, file);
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
