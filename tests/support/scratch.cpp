#include "tests/support/scratch.h"

#include "tests/support/files.h"

namespace foonkb::test {

std::filesystem::path scratch_folder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(FOONKB_TEST_SCRATCH) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::filesystem::path scratch_path(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(FOONKB_TEST_SCRATCH) / relative;
  std::filesystem::create_directories(path.parent_path());
  return path;
}

std::filesystem::path write_scratch_file(const std::string& relative, const std::string& bytes) {
  return write_file(scratch_path(relative), bytes);
}

}  // namespace foonkb::test
