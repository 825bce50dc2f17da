// What every fuzz target shares: the bytes as text, and the one outcome a hostile input may have
// besides success, a foonkb::Error. Any other exception, a crash or a sanitizer report is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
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

}  // namespace foonkb::fuzz
