// FOON text recipes (.txt): O (object), S (state), M (motion) lines, units separated by "//",
// "#" comment lines ("# Source: <url>" is kept in the source details). The rules for the real
// dataset's variants (CRLF, "contains [..]", category tags, times) are in foon_text.cpp.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "importers/recipe_reader.h"

namespace foonkb {

// Source: kind "foon-text", name = file stem, content hash of the bytes.
ReadResult read_foon_text(const std::filesystem::path& path, const ReadOptions& options = {});

// Parses `bytes`; `file` names the input in messages and warnings.
ReadResult parse_foon_text(std::string_view bytes, const std::string& file, const ReadOptions& options = {});

}  // namespace foonkb
