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
// Error(Failed) when it cannot be read.
ReadResult read_recipe_file(const std::filesystem::path& path, const ReadOptions& options = {});

// Fills the source's kind, name (the file's stem), path and content hash for a file read as `bytes`.
void name_file_source(Source& source, std::string kind, const std::filesystem::path& path, std::string_view bytes);

// The whole file as bytes (Error(Failed) naming the file when it cannot be read).
std::string read_file_bytes(const std::filesystem::path& path);

}  // namespace foonkb
