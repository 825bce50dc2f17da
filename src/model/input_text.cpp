#include "src/model/input_text.h"

#include <algorithm>

#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/input_limits.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

// Byte offset of the first control character that `allowed` does not let through, or npos. C1
// controls (U+0080..U+009F) are the two bytes C2 80..C2 9F in valid UTF-8.
template <class Allowed>
size_t control_offset(std::string_view text, Allowed allowed) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte < 0x20 || byte == 0x7F) && !allowed(byte)) return i;
    if (byte == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F) return i;
  }
  return std::string_view::npos;
}

std::string hex_byte(unsigned char byte) {
  constexpr char digits[] = "0123456789ABCDEF";
  return std::string("0x") + digits[byte >> 4] + digits[byte & 15];
}

}  // namespace

std::optional<TextProblem> line_problem(std::string_view line) {
  if (const size_t bad = invalid_utf8_offset(line); bad != std::string_view::npos)
    return TextProblem{bad + 1, "the file is not UTF-8: invalid byte at column " + std::to_string(bad + 1)};
  if (const size_t cr = line.find('\r'); cr != std::string_view::npos)
    return TextProblem{cr + 1, "a carriage return without a line feed at column " + std::to_string(cr + 1) +
                                   ": lines must end in LF or CRLF"};
  if (const size_t control = control_offset(line, [](unsigned char byte) { return byte == '\t'; });
      control != std::string_view::npos) {
    const auto byte = static_cast<unsigned char>(line[control] == '\xC2' ? line[control + 1] : line[control]);
    return TextProblem{control + 1, "control character " + hex_byte(byte) + " at column " + std::to_string(control + 1) +
                                        " (NUL and other control characters are refused)"};
  }
  if (line.size() > limits::kLineBytes)
    return TextProblem{limits::kLineBytes + 1, "a line of " + std::to_string(line.size()) +
                                                   " bytes, longer than the limit of " + std::to_string(limits::kLineBytes)};
  return std::nullopt;
}

void require_clean_lines(std::string_view text, const std::string& file) {
  int number = 1;
  for (size_t begin = 0; begin <= text.size(); ++number) {
    size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r' && end < text.size()) line.remove_suffix(1);
    if (auto problem = line_problem(line)) throw Error(ErrorKind::BadInput, problem->message, {file, number});
    begin = end + 1;
  }
}

std::optional<std::string> label_problem(std::string_view label, LabelRole role) {
  if (label.size() > limits::kLabelBytes)
    return "a label of " + std::to_string(label.size()) + " bytes, longer than the limit of " +
           std::to_string(limits::kLabelBytes);
  if (invalid_utf8_offset(label) != std::string_view::npos) return "a label that is not UTF-8";
  if (control_offset(label, [](unsigned char) { return false; }) != std::string_view::npos)
    return "a label with a control character (NUL, tab, line ends and the like are refused)";
  const bool may_be_empty = role == LabelRole::Ingredient || role == LabelRole::Related;
  if (!may_be_empty && trim(label).empty()) return "an empty label";
  // The FOON text format: "S<id> TAB state {ingredient, ...} [related]".
  if (role != LabelRole::Object && role != LabelRole::Motion && label.find_first_of("{}[]") != std::string_view::npos)
    return "a bracket or brace in a state, ingredient or related object label (FOON text uses them around ingredients and related objects)";
  if (role == LabelRole::Ingredient && label.find(',') != std::string_view::npos)
    return "a comma in an ingredient (FOON text separates ingredients with commas)";
  return std::nullopt;
}

std::optional<std::string> recipe_label_problem(const Recipe& recipe) {
  const auto quoted = [](const std::string& what, std::string_view label) {
    return what + " '" + std::string(label.substr(0, 60)) + (label.size() > 60 ? "..." : "") + "': ";
  };
  for (size_t u = 0; u < recipe.units.size(); ++u) {
    const FunctionalUnit& unit = recipe.units[u].unit;
    const std::string at = "unit " + std::to_string(u + 1) + ": ";
    if (auto problem = label_problem(unit.motion, LabelRole::Motion)) return at + quoted("motion", unit.motion) + *problem;
    for (const auto* side : {&unit.inputs, &unit.outputs})
      for (const UnitObject& object : *side) {
        if (auto problem = label_problem(object.node.label, LabelRole::Object))
          return at + quoted("object", object.node.label) + *problem;
        for (const State& state : object.node.states) {
          if (auto problem = label_problem(state.label, LabelRole::State)) return at + quoted("state", state.label) + *problem;
          for (const std::string& ingredient : state.ingredients)
            if (auto problem = label_problem(ingredient, LabelRole::Ingredient))
              return at + quoted("ingredient", ingredient) + *problem;
          if (auto problem = label_problem(state.related, LabelRole::Related))
            return at + quoted("related object", state.related) + *problem;
          if (!trim(state.related).empty() && normalize_label(state.label) == "contains")
            return at + quoted("related object", state.related) +
                   "a related object of a 'contains' state (FOON text reads [...] after 'contains' as ingredients)";
        }
      }
  }
  return std::nullopt;
}

std::optional<std::string> json_string_problem(std::string_view text) {
  if (invalid_utf8_offset(text) != std::string_view::npos) return "a string that is not UTF-8";
  if (control_offset(text, [](unsigned char byte) { return byte == '\n' || byte == '\r' || byte == '\t'; }) !=
      std::string_view::npos)
    return "a string with NUL or another control character";
  return std::nullopt;
}

}  // namespace foonkb
