// Reading recipe files into model values: FOON text (.txt) and FOON JSON (.json), chosen by the
// file's extension. A reader never touches the store; the caller merges what it returns.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "src/model/foon.h"

namespace foonkb {

struct ReadOptions {
  // Leave out a unit with a structural error (listed in skipped_units) instead of failing the file.
  bool skip_bad_units = false;
};

struct ReadResult {
  Recipe recipe;                           // recipe.warnings: values parsed with a fallback
  std::vector<std::string> skipped_units;  // "file:line: why", each unit left out
};

// Reads `path` by its extension; throws Error(BadInput) for another extension or a bad file,
// Error(NotFound) when it cannot be opened (src/model/input_file.h).
ReadResult read_recipe_file(const std::filesystem::path& path, const ReadOptions& options = {});

// The parser of one format: bytes, the file name for messages, the options.
using ParseRecipe = ReadResult (*)(std::string_view bytes, const std::string& file, const ReadOptions& options);

// Reads `path` whole and parses it with `parse`; the source gets `kind`, the file's stem as name,
// its path and the content hash of its bytes. A file that yields no unit is refused (BadInput).
ReadResult read_recipe_with(ParseRecipe parse, std::string kind, const std::filesystem::path& path,
                            const ReadOptions& options);

}  // namespace foonkb
