// What the use cases need around their files: atomic text output, a file's content hash read in
// pieces, and the time stamp that provenance records.
#pragma once

#include <filesystem>
#include <string>

namespace foonkb::pipeline {

// Writes `text` to `path` through a temporary file beside it (exporters' write_output_file), so a
// failed run never leaves half a file. Throws Error(Failed) naming the file.
void write_text_file(const std::filesystem::path& path, const std::string& text);

// content_hash() of the file's bytes, read in pieces (videos need not fit in memory).
// Throws Error(NotFound) when the file cannot be read.
std::string file_content_hash(const std::filesystem::path& path);

// Now, in UTC, as ISO 8601 ("2026-12-15T15:04:05Z").
std::string utc_now_iso8601();

}  // namespace foonkb::pipeline
