// The limits every input is held to, in one place (docs/formats.md lists them). An input past one
// is refused with its file, line or JSON path and the limit, before it can exhaust memory, the stack
// or a later stage. They sit far above anything a real recipe, kitchen or subtitle file needs.
#pragma once

#include <cstddef>
#include <cstdint>

namespace foonkb::limits {

// Bytes of one input file (recipe, subtitles, any JSON input).
inline constexpr std::size_t kFileBytes = 256u << 20;
// Bytes of one line of a line-oriented file (FOON text, SRT, WebVTT).
inline constexpr std::size_t kLineBytes = 64u << 10;
// Bytes of one label (object, state, motion, ingredient, related object).
inline constexpr std::size_t kLabelBytes = 1024;
// Nesting of arrays and objects in a JSON document.
inline constexpr int kJsonDepth = 64;
// Magnitude of a JSON number: larger ones lose integer precision in a double, and sums of them
// overflow (a cost of 1e308 once read as a cycle).
inline constexpr double kJsonNumber = 1e15;
// A FOON dataset id (O<id>, S<id>, M<id>).
inline constexpr std::int64_t kDatasetId = 2147483647;

}  // namespace foonkb::limits
