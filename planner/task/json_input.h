// Reading the task planner's JSON inputs: a parse error names the file and line, and a document is
// checked against its schema from data/schemas/ (built into the program), naming the file and the
// JSON path of the first violation. Both throw Error(BadInput).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace foonkb::task {

std::string read_text_file(const std::filesystem::path& file);  // Error(NotFound) when missing
nlohmann::json parse_json(std::string_view text, const std::string& file);
// schema: "motion_library", "environment", "targets", "plan", "grounding" or "forms".
void check_schema(const nlohmann::json& document, std::string_view schema, const std::string& file);

// A file of the data folder: $FOONKB_DATA_DIR/name, else the source tree's data/name.
std::filesystem::path default_data_file(std::string_view name);

// Throws Error(BadInput) with `message` at `file` and JSON `path`.
[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& message);

// "/objects/3/place" from parts.
std::string json_path(std::string_view base, std::string_view key);
std::string json_path(std::string_view base, size_t index);

}  // namespace foonkb::task
