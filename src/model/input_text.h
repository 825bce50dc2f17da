// Text as it enters foonkb, checked in one place for every importer and for LLM replies: valid
// UTF-8 (no overlong forms, surrogates or code points past U+10FFFF), no NUL or other control
// character, lines within limits::kLineBytes; and what makes a label acceptable. Anything refused
// here is never stored, so no export can later fail on it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "src/model/foon.h"

namespace foonkb {

struct TextProblem {
  size_t column = 0;  // 1-based, in bytes
  std::string message;
};

// What is wrong with one line (without its line end), or nullopt: invalid UTF-8 ("the file is not
// UTF-8: invalid byte at column 6"), a control character (C0 but tab, DEL, C1; a CR inside the line
// included), more than limits::kLineBytes.
std::optional<TextProblem> line_problem(std::string_view line);

// Every line of `text` held to line_problem; lines end in LF or CRLF, and a file that ends its lines
// in CR alone is refused as such (it would read as one long line). Throws Error(BadInput) at `file`
// and the 1-based line.
void require_clean_lines(std::string_view text, const std::string& file);

// What a label names; the FOON text format reserves different characters in each (docs/formats.md).
enum class LabelRole { Object, Motion, State, Ingredient, Related };

// Why `label` cannot be a label in `role`, or nullopt when it can: longer than limits::kLabelBytes,
// invalid UTF-8, a control character (tab and line ends included); empty (after trimming) for an
// object, motion or state; a bracket or brace in a state, ingredient or related object, a comma in
// an ingredient. What passes is exactly what the FOON text export writes back unchanged.
std::optional<std::string> label_problem(std::string_view label, LabelRole role);

// The first label of `recipe` that label_problem refuses, as "unit 3: ingredient 'a, b': why".
std::optional<std::string> recipe_label_problem(const Recipe& recipe);

// Why a JSON string value cannot be kept, or nullopt: invalid UTF-8, NUL or a control character
// other than tab and line ends.
std::optional<std::string> json_string_problem(std::string_view text);

}  // namespace foonkb
