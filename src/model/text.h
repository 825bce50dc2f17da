// Text helpers every layer shares: trimming and joining. Script-aware helpers for subtitles
// (UTF-8 code points, edit distance, tokens) are in importers/video/text.h.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace foonkb {

// `text` without leading and trailing ASCII whitespace (space, \t, \n, \v, \f, \r).
std::string_view trim(std::string_view text);

// The items with `separator` between each two: join({"a", "b"}, ", ") == "a, b".
std::string join(const std::vector<std::string>& items, std::string_view separator);

}  // namespace foonkb
