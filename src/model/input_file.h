// Reading input files whole: the one place that opens them, so every failure names the file.
// `what` says what the file is for in the message ("cannot read the kitchen file: No such file or
// directory"); the path goes into the error's Location.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <initializer_list>
#include <string>
#include <string_view>

namespace foonkb {

// The file's bytes. Error(NotFound) when it cannot be opened (missing, a folder, no permission),
// Error(Failed) when reading it fails part way, Error(BadInput) when it is larger than limits::kFileBytes.
std::string read_file(const std::filesystem::path& path, std::string_view what = "file");

// `text` as JSON: the one place every JSON input (files and LLM replies) is parsed. Error(BadInput)
// at `file` and the line of a syntax error, the message giving
// nlohmann's reason with its line and column. Refused with the JSON path of the value: nesting past
// limits::kJsonDepth, a number past limits::kJsonNumber (1e400 included), a string with NUL or
// another control character.
nlohmann::json parse_json(std::string_view text, const std::string& file);

// read_file, then parse_json.
nlohmann::json read_json_file(const std::filesystem::path& path, std::string_view what = "file");

// For an input format without a schema: Error(BadInput) at `file` and `path`/<key> for the first key
// of the JSON object `object` that is not one of `known`, naming the closest known key ("state" for
// "states"). A value that is no object is the caller's to refuse.
void refuse_unknown_keys(const nlohmann::json& object, std::initializer_list<std::string_view> known,
                         const std::string& file, const std::string& path);

}  // namespace foonkb
