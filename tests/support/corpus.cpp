#include "tests/support/corpus.h"

#include <algorithm>
#include <cstdlib>

#include "tests/support/skip.h"

namespace foonkb::test {

std::filesystem::path corpus_folder() {
  const char* folder = std::getenv("FOON_CORPUS_DIR");
  if (!folder || !*folder) skip_test("FOON_CORPUS_DIR is not set to the FOON-111 folder");
  if (!std::filesystem::is_directory(folder))
    skip_test(std::string("FOON_CORPUS_DIR names no folder: ") + folder);
  return folder;
}

std::vector<std::filesystem::path> corpus_files(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace foonkb::test
