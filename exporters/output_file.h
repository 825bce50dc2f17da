// Writing an export or a tree to a file without ever leaving half of it behind: the text goes to a
// temporary file beside the target, which replaces the target only once it is complete.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace foonkb {

// Calls `write` with a stream to `path`; throws Error(Failed) naming the file when writing fails.
void write_output_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace foonkb
