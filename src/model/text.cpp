#include "src/model/text.h"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace foonkb {

namespace {

std::string lower_ascii(std::string_view text) {
  std::string lower(text);
  for (char& c : lower)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return lower;
}

// Decodes one code point at `at`; returns its length in bytes, 0 when invalid.
size_t decode(std::string_view text, size_t at, char32_t& out) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  size_t length = 0;
  char32_t value = 0, minimum = 0;
  if (lead < 0x80) { out = lead; return 1; }
  if ((lead & 0xE0) == 0xC0) { length = 2; value = lead & 0x1F; minimum = 0x80; }
  else if ((lead & 0xF0) == 0xE0) { length = 3; value = lead & 0x0F; minimum = 0x800; }
  else if ((lead & 0xF8) == 0xF0) { length = 4; value = lead & 0x07; minimum = 0x10000; }
  else return 0;
  if (at + length > text.size()) return 0;
  for (size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
    value = (value << 6) | (byte(at + i) & 0x3F);
  }
  // Overlong forms, surrogates and values past U+10FFFF are not UTF-8.
  if (value < minimum || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return 0;
  out = value;
  return length;
}

bool is_separator(char32_t c) {
  if (c < 0x80) return !(std::isalnum(static_cast<int>(c)) || c == '\'');
  // General punctuation, CJK symbols and punctuation, full-width punctuation.
  return (c >= 0x2000 && c <= 0x206F) || (c >= 0x3000 && c <= 0x3003) || (c >= 0x3008 && c <= 0x3011) ||
         c == 0x30FB || (c >= 0xFF01 && c <= 0xFF0F) || (c >= 0xFF1A && c <= 0xFF20) || c == 0xFFFD;
}

}  // namespace

std::string_view trim(std::string_view text) {
  constexpr std::string_view spaces = " \t\n\v\f\r";
  const size_t begin = text.find_first_not_of(spaces);
  if (begin == std::string_view::npos) return {};
  return text.substr(begin, text.find_last_not_of(spaces) - begin + 1);
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string text;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += separator;
    text += items[i];
  }
  return text;
}

size_t invalid_utf8_offset(std::string_view text) {
  for (size_t at = 0; at < text.size();) {
    char32_t ignored;
    const size_t length = decode(text, at, ignored);
    if (length == 0) return at;
    at += length;
  }
  return std::string_view::npos;
}

std::u32string to_code_points(std::string_view text) {
  std::u32string result;
  for (size_t at = 0; at < text.size();) {
    char32_t value;
    const size_t length = decode(text, at, value);
    result.push_back(length ? value : U'\uFFFD');
    at += length ? length : 1;
  }
  return result;
}

std::string to_utf8(std::u32string_view code_points) {
  std::string result;
  for (char32_t c : code_points) {
    if (c < 0x80) {
      result += static_cast<char>(c);
    } else if (c < 0x800) {
      result += static_cast<char>(0xC0 | (c >> 6));
      result += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      result += static_cast<char>(0xE0 | (c >> 12));
      result += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      result += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      result += static_cast<char>(0xF0 | (c >> 18));
      result += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      result += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      result += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return result;
}

bool is_cjk(char32_t c) {
  return (c >= 0x3040 && c <= 0x30FF) ||  // hiragana, katakana
         (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x4E00 && c <= 0x9FFF) ||  // ideographs
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFF66 && c <= 0xFF9F) ||  // compatibility, half-width kana
         c == 0x3005;                                                   // 々
}

std::u32string comparable(std::string_view text) {
  std::u32string result;
  bool pending_space = false;
  for (char32_t c : to_code_points(text)) {
    if (c >= 0xFF10 && c <= 0xFF5A && !is_separator(c)) c -= 0xFEE0;  // full-width letters and digits
    if (c < 0x80 && c >= 'A' && c <= 'Z') c += 'a' - 'A';
    if (is_separator(c)) {
      pending_space = !result.empty();
      continue;
    }
    if (pending_space && !is_cjk(c) && !is_cjk(result.back())) result.push_back(U' ');
    pending_space = false;
    result.push_back(c);
  }
  return result;
}

size_t edit_distance(std::u32string_view a, std::u32string_view b) {
  std::vector<size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), size_t{0});
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

double similarity(std::u32string_view a, std::u32string_view b) {
  const size_t longer = std::max(a.size(), b.size());
  if (longer == 0) return 1.0;
  return 1.0 - static_cast<double>(edit_distance(a, b)) / static_cast<double>(longer);
}

double substring_similarity(std::u32string_view pattern, std::u32string_view text) {
  if (pattern.empty()) return 1.0;
  // Sellers' algorithm: the first row is all zeros, so a match may start anywhere in `text`.
  std::vector<size_t> column(pattern.size() + 1);
  std::iota(column.begin(), column.end(), size_t{0});
  size_t best = pattern.size();
  for (char32_t c : text) {
    size_t diagonal = column[0];
    column[0] = 0;
    for (size_t i = 1; i <= pattern.size(); ++i) {
      const size_t left = column[i];
      column[i] = std::min({column[i] + 1, column[i - 1] + 1, diagonal + (pattern[i - 1] == c ? 0 : 1)});
      diagonal = left;
    }
    best = std::min(best, column[pattern.size()]);
  }
  return 1.0 - static_cast<double>(best) / static_cast<double>(pattern.size());
}

std::vector<std::u32string> tokens(std::string_view text) {
  std::vector<std::u32string> result;
  std::u32string word;
  for (char32_t c : comparable(text)) {
    if (c == U' ' || is_cjk(c)) {
      if (!word.empty()) result.push_back(std::move(word));
      word.clear();
      if (c != U' ') result.push_back(std::u32string(1, c));
    } else {
      word.push_back(c);
    }
  }
  if (!word.empty()) result.push_back(std::move(word));
  return result;
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  const std::u32string wanted = to_code_points(lower_ascii(word));
  std::string best;
  size_t best_distance = std::max<size_t>(2, wanted.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const size_t distance = edit_distance(wanted, to_code_points(lower_ascii(candidate)));
    if (distance < best_distance) best = candidate, best_distance = distance;
  }
  return best;
}

std::string did_you_mean(const std::string& suggestion) {
  return suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?";
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  return did_you_mean(closest_match(word, candidates));
}

}  // namespace foonkb
