// The FOON-111 corpus, read in place from the folder $FOON_CORPUS_DIR names (never copied into the tree).
#pragma once

#include <filesystem>
#include <vector>

namespace foonkb::test {

// $FOON_CORPUS_DIR; skips the calling test (skip.h) when it does not name a folder.
std::filesystem::path corpus_folder();

// The FOON text files of a corpus folder, sorted by name.
std::vector<std::filesystem::path> corpus_files(const std::filesystem::path& folder);

}  // namespace foonkb::test
