// Checking the task planner's JSON inputs (read by src/model/input_file.h, whose parse errors name
// the file and line): a document is checked against its schema from data/schemas/ (built into the
// program), naming the file and the JSON path of the first violation. Both throw Error(BadInput).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "embedded/foonkb/task/schemas.h"
#include "src/model/embedded_text.h"
#include "src/model/input_file.h"

namespace foonkb::task {

// schema: schemas::motion_library, schemas::environment, schemas::targets, schemas::plan, schemas::grounding, schemas::forms or schemas::object_geometry.
void check_schema(const nlohmann::json& document, const EmbeddedText& schema, const std::string& file);

// A file of the data folder: $FOONKB_DATA_DIR/name, else the source tree's data/name.
std::filesystem::path default_data_file(std::string_view name);

// Throws Error(BadInput) with `message` at `file` and JSON `path`.
[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& message);

// "/objects/3/place" from parts.
std::string json_path(std::string_view base, std::string_view key);
std::string json_path(std::string_view base, size_t index);

}  // namespace foonkb::task
