// corpus_files: the FOON corpus folder's recipe files read for benchmarks, in file-name order, with
// units that fail to parse skipped (the corpus has a few).
#pragma once

#include <algorithm>
#include <filesystem>
#include <vector>

#include "importers/recipe_reader.h"
#include "src/model/foon.h"

namespace foonkb::bench {

inline std::vector<Recipe> read_corpus(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<Recipe> recipes;
  for (const auto& file : files) recipes.push_back(read_recipe_file(file, ReadOptions{.skip_bad_units = true}).recipe);
  return recipes;
}

}  // namespace foonkb::bench
