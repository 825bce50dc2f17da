// Reading a FOON JSON document field by field (importers/foon_json.cpp, foon_api_json.cpp): a field
// that is malformed throws BadField with its JSON path, which the reader turns into an Error naming
// the file, or into a skipped unit.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "src/model/input_text.h"

namespace foonkb::json_fields {

// A malformed field at a JSON path.
struct BadField {
  std::string path, message;
};

// The member `key` of `object`, or null when it has none.
const nlohmann::json& member(const nlohmann::json& object, const char* key);

// `text` when it passes the model's label rules (src/model/input_text.h), the rules foonkb's own
// JSON and the FOON text are read by; BadField at `path` otherwise.
std::string checked_label(std::string text, LabelRole role, const std::string& path);

}  // namespace foonkb::json_fields
