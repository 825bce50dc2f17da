#include "src/graph/state_syntax.h"

#include <optional>
#include <vector>

#include "src/model/identity.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

[[noreturn]] void refuse_state(const Location& where, const std::string& message) {
  throw Error(ErrorKind::BadInput, message, where);
}

// Splits "a, b,, c" into its entries (normalisation drops the empty ones later).
std::vector<std::string> split_list(std::string_view text) {
  std::vector<std::string> entries;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string_view::npos) comma = text.size();
    entries.emplace_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return entries;
}

}  // namespace

State parse_state(std::string_view text, const Location& where) {
  const size_t open = text.find_first_of("{[");
  State state{normalize_label(text.substr(0, open))};
  if (state.label.empty()) refuse_state(where, "state \"" + std::string(text) + "\" has no label");
  if (text.substr(0, open).find_first_of("}]") != std::string_view::npos)
    refuse_state(where, "state \"" + std::string(text) + "\" has an unbalanced bracket");
  size_t position = open;
  auto take_group = [&](char opening, char closing) -> std::optional<std::string_view> {
    if (position == std::string_view::npos || text[position] != opening) return std::nullopt;
    const size_t close = text.find(closing, position + 1);
    if (close == std::string_view::npos)
      refuse_state(where, "state \"" + std::string(text) + "\": '" + opening + "' without '" + closing + "'");
    std::string_view inside = text.substr(position + 1, close - position - 1);
    position = text.find_first_not_of(" \t", close + 1);
    return inside;
  };
  if (auto ingredients = take_group('{', '}')) state.ingredients = split_list(*ingredients);
  if (auto related = take_group('[', ']')) state.related = std::string(*related);
  if (position != std::string_view::npos)
    refuse_state(where, "state \"" + std::string(text) + "\": expected label{ingredients}[related], found \"" +
                   std::string(text.substr(position)) + "\"");
  canonicalize(state);
  return state;
}

Goal parse_goal(std::string_view label, const std::vector<std::string>& states, int level) {
  Goal goal{ObjectNode{normalize_label(label)}, static_cast<ReferenceLevel>(level)};
  if (goal.node.label.empty()) throw Error(ErrorKind::Usage, "--goal needs an object label");
  for (const std::string& text : states) {
    try {
      goal.node.states.push_back(parse_state(text));
    } catch (const Error& error) {
      throw Error(ErrorKind::Usage, "--state: " + error.message());
    }
  }
  canonicalize(goal.node);
  return goal;
}

std::string state_text(const State& state) {
  std::string text = state.label;
  if (!state.ingredients.empty()) {
    text += '{';
    text += join(state.ingredients, ", ");
    text += '}';
  }
  if (!state.related.empty()) text += '[' + state.related + ']';
  return text;
}

std::string object_text(const ObjectNode& node) {
  std::string text = node.label;
  for (const State& state : node.states) text += ' ' + state_text(state);
  return text;
}

}  // namespace foonkb
