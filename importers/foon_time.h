// Video times of FOON motion lines. Forms: "Assumed" (any case, also "Assume": no time), "m:ss",
// and three-part times, which the dataset writes both as h:mm:ss and as m:ss:hundredths
// ("0:53:75" = 53.75 s). Which one is decided from the values of the whole file: a file that
// writes no two-part m:ss time uses h:mm:ss throughout (as ACT-0009 does); in a file that also
// writes m:ss the three-part times are m:ss:hundredths; a third part above 59 is always
// hundredths. Anything else ("3:0s7", "1:116") is malformed: kept as text, no seconds.
#pragma once

#include <optional>
#include <string_view>

namespace foonkb {

enum class ThreePartTimes { Hundredths, Hours };

struct ParsedTime {
  bool malformed = false;
  std::optional<double> seconds;  // none for "Assumed", empty or malformed text
};

ParsedTime parse_foon_time(std::string_view text, ThreePartTimes three_part);

// Is `text` a two-part m:ss time (the evidence that a file's three-part times are hundredths)?
bool is_two_part_time(std::string_view text);

}  // namespace foonkb
