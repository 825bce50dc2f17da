// Where tests write: everything goes under the build's scratch folder (FOONKB_TEST_SCRATCH).
#pragma once

#include <filesystem>
#include <string>

namespace foonkb::test {

// An empty folder <scratch>/<name> (name may hold '/'), removed first when it exists: one per test.
std::filesystem::path scratch_folder(const std::string& name);

// The path <scratch>/<relative> with its parent folders made; a file already there is kept.
std::filesystem::path scratch_path(const std::string& relative);

// Writes `bytes` as the whole of the file <scratch>/<relative> and returns its path.
std::filesystem::path write_scratch_file(const std::string& relative, const std::string& bytes);

}  // namespace foonkb::test
