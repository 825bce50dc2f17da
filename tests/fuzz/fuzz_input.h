// What every fuzz target shares: the bytes as text, and the one outcome a hostile input may have
// besides success, a foonkb::Error. Any other exception, a crash or a sanitizer report is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "src/model/error.h"

namespace foonkb::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `parse`; a refusal (foonkb::Error) is an expected outcome, and its kind must be one of the
// kinds the CLI maps to an exit code.
template <class Parse>
void refusal_allowed(Parse&& parse) {
  try {
    parse();
  } catch (const Error& error) {
    const int kind = static_cast<int>(error.kind());
    if (kind < 1 || kind > 4) __builtin_trap();
  }
}

// Writes the bytes to a file of this process in the temporary folder, named with `extension`, and
// runs `read` on its path: for the readers the commands give a path (they read files only).
template <class Read>
void with_file(std::string_view bytes, const std::string& extension, Read&& read) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("foonkb_fuzz_" + std::to_string(getpid()) + extension);
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  read(file);
  std::filesystem::remove(file);
}

}  // namespace foonkb::fuzz
