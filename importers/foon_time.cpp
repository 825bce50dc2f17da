#include "importers/foon_time.h"

#include <vector>

#include "src/model/identity.h"

namespace foonkb {
namespace {

// The ':'-separated parts of `text` when each is 1 to 3 digits, else none.
std::optional<std::vector<int>> digit_parts(std::string_view text) {
  std::vector<int> parts;
  size_t begin = 0;
  while (true) {
    size_t end = text.find(':', begin);
    std::string_view part = text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
    if (part.empty() || part.size() > 3) return std::nullopt;
    int value = 0;
    for (char c : part) {
      if (c < '0' || c > '9') return std::nullopt;
      value = value * 10 + (c - '0');
    }
    parts.push_back(value);
    if (end == std::string_view::npos) return parts;
    begin = end + 1;
  }
}

}  // namespace

bool is_two_part_time(std::string_view text) {
  auto parts = digit_parts(text);
  return parts && parts->size() == 2;
}

ParsedTime parse_foon_time(std::string_view text, ThreePartTimes three_part) {
  const std::string word = normalize_label(text);
  if (word.empty() || word == "assumed" || word == "assume") return {};
  auto parts = digit_parts(word);
  const ParsedTime malformed{true, std::nullopt};
  if (!parts) return malformed;
  const std::vector<int>& p = *parts;
  if (p.size() == 2) {
    if (p[1] > 59) return malformed;
    return {false, p[0] * 60.0 + p[1]};
  }
  if (p.size() != 3 || p[1] > 59) return malformed;
  if (three_part == ThreePartTimes::Hours && p[2] <= 59) return {false, p[0] * 3600.0 + p[1] * 60.0 + p[2]};
  if (p[2] > 99) return malformed;
  return {false, p[0] * 60.0 + p[1] + p[2] / 100.0};
}

}  // namespace foonkb
