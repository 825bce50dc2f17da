// Text helpers every layer shares: trimming and joining; and for subtitles in any script, UTF-8
// validation and code points, the edit distance used to decide that two OCR readings are "the same
// subtitle", and the tokens that word-level scores count (words for space-separated scripts; single
// characters for Japanese and Chinese, which have no word separators).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace foonkb {

// `text` without leading and trailing ASCII whitespace (space, \t, \n, \v, \f, \r).
std::string_view trim(std::string_view text);

// The items with `separator` between each two: join({"a", "b"}, ", ") == "a, b".
std::string join(const std::vector<std::string>& items, std::string_view separator);

// Byte offset of the first invalid UTF-8 sequence, or npos when `text` is valid UTF-8.
size_t invalid_utf8_offset(std::string_view text);

// Code points of valid UTF-8 text (invalid bytes become U+FFFD).
std::u32string to_code_points(std::string_view text);
std::string to_utf8(std::u32string_view code_points);

// Is this a CJK ideograph, kana or full-width form (a script written without spaces)?
bool is_cjk(char32_t code_point);

// Lower-cased ASCII, punctuation and symbols removed, whitespace collapsed, no space next to a
// CJK character: the form in which readings are compared.
std::u32string comparable(std::string_view text);

// Levenshtein distance over code points.
size_t edit_distance(std::u32string_view a, std::u32string_view b);
// 1 - distance / longer length (1 for two empty strings).
double similarity(std::u32string_view a, std::u32string_view b);
// Best similarity of `pattern` to any substring of `text` (approximate substring match).
double substring_similarity(std::u32string_view pattern, std::u32string_view text);

// The candidate nearest to `word` by edit distance (normalised labels compared), when it is near
// enough to be a typing slip ("onoin" for "onion"); "" when none is.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);
// "; did you mean 'onion'?" for a suggestion, "" for none: the tail of a message about `word`.
std::string did_you_mean(const std::string& suggestion);
// The same for the candidates' closest match to `word`.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// Scoring tokens: words of the comparable form, with every CJK character its own token.
std::vector<std::u32string> tokens(std::string_view text);

}  // namespace foonkb
