// Reading and writing whole files in tests.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace foonkb::test {

// The bytes of `file`; throws when it cannot be read, so that a missing file never reads as empty.
std::string read_file(const std::filesystem::path& file);

// `file` parsed as JSON (throws when it is not JSON).
nlohmann::json read_json(const std::filesystem::path& file);

// Writes `bytes` as the whole of `file` and returns its path; throws when it cannot be written.
std::filesystem::path write_file(const std::filesystem::path& file, const std::string& bytes);

}  // namespace foonkb::test
