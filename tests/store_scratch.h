// Test helpers for the store, import and CLI tests: fresh scratch folders and database files
// under FOONKB_TEST_SCRATCH, the project's own FOON recipes, and the optional FOON corpus.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace foonkb::testing {

// An empty folder FOONKB_TEST_SCRATCH/<name>, removed first when it exists.
inline std::filesystem::path scratch_folder(const std::string& name) {
  std::filesystem::path folder = std::filesystem::path(FOONKB_TEST_SCRATCH) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// data/foon/<name>.txt of the source tree.
inline std::filesystem::path project_recipe(const std::string& name) {
  return std::filesystem::path(FOONKB_SOURCE_DIR) / "data" / "foon" / (name + ".txt");
}

// $FOON_CORPUS_DIR when it names a folder, else empty (the test then skips with a message).
inline std::filesystem::path corpus_folder() {
  const char* folder = std::getenv("FOON_CORPUS_DIR");
  if (!folder || !*folder || !std::filesystem::is_directory(folder)) return {};
  return folder;
}

}  // namespace foonkb::testing
