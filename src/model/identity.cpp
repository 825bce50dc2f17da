#include "src/model/identity.h"

#include <algorithm>
#include <array>

namespace foonkb {
namespace {

// Characters that separate parts of a key; inside labels they are escaped with '\'.
constexpr std::string_view kSeparators = "\\|;{}[],&#:";

// A table, not a search of kSeparators per character: keys are made for every object of every merge.
constexpr std::array<bool, 256> kIsSeparator = [] {
  std::array<bool, 256> table{};
  for (char c : kSeparators) table[static_cast<unsigned char>(c)] = true;
  return table;
}();

void append_escaped(std::string& out, std::string_view label) {
  size_t plain = 0;  // label[plain..at) has no separator
  for (size_t at = 0; at < label.size(); ++at) {
    if (!kIsSeparator[static_cast<unsigned char>(label[at])]) continue;
    out.append(label, plain, at - plain);
    out += '\\';
    plain = at;
  }
  out.append(label, plain);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

void sort_unique(std::vector<std::string>& values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
}

std::string unit_object_key(const UnitObject& object) {
  return (object.in_motion ? "1:" : "0:") + object_key(object.node);
}

void append_side(std::string& key, const std::vector<UnitObject>& side) {
  std::vector<std::string> keys;
  keys.reserve(side.size());
  for (const UnitObject& object : side) keys.push_back(unit_object_key(object));
  sort_unique(keys);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i) key += '&';
    key += keys[i];
  }
}

// Already what normalize_label makes of it: no capital, no whitespace but single inner spaces.
// Most labels are (canonicalize runs on every object of every merge), so they are kept as they are.
bool is_normal_label(std::string_view text) {
  for (size_t at = 0; at < text.size(); ++at) {
    const char c = text[at];
    if (c >= 'A' && c <= 'Z') return false;
    if (is_space(c) && (c != ' ' || at == 0 || at + 1 == text.size() || text[at - 1] == ' ')) return false;
  }
  return true;
}

void normalize_in_place(std::string& label) {
  if (!is_normal_label(label)) label = normalize_label(label);
}

}  // namespace

std::string normalize_label(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool pending_space = false;
  for (char c : text) {
    if (is_space(c)) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out += ' ';
    pending_space = false;
    out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  return out;
}

std::set<std::string> object_labels(const Recipe& recipe) {
  std::set<std::string> labels;
  for (const UnitOccurrence& occurrence : recipe.units)
    for (const auto* side : {&occurrence.unit.inputs, &occurrence.unit.outputs})
      for (const UnitObject& object : *side) {
        labels.insert(normalize_label(object.node.label));
        for (const State& state : object.node.states) {
          if (!state.related.empty()) labels.insert(normalize_label(state.related));
          for (const std::string& ingredient : state.ingredients) labels.insert(normalize_label(ingredient));
        }
      }
  return labels;
}

void canonicalize(State& state) {
  normalize_in_place(state.label);
  normalize_in_place(state.related);
  for (std::string& ingredient : state.ingredients) normalize_in_place(ingredient);
  std::erase(state.ingredients, std::string());
  sort_unique(state.ingredients);
}

void canonicalize(ObjectNode& node) {
  normalize_in_place(node.label);
  for (State& state : node.states) canonicalize(state);
  if (node.states.size() < 2) return;
  // Each key made once, not once per comparison: canonicalize runs for every object of every merge.
  std::vector<std::pair<std::string, State>> keyed;
  keyed.reserve(node.states.size());
  for (State& state : node.states) keyed.emplace_back(state_key(state), std::move(state));
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  keyed.erase(std::unique(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
              keyed.end());
  node.states.clear();
  for (auto& [key, state] : keyed) node.states.push_back(std::move(state));
}

void canonicalize(FunctionalUnit& unit) {
  normalize_in_place(unit.motion);
  for (UnitObject& object : unit.inputs) canonicalize(object.node);
  for (UnitObject& object : unit.outputs) canonicalize(object.node);
}

namespace {

void append_state_key(std::string& key, const State& state, ReferenceLevel level) {
  append_escaped(key, state.label);
  if (level != ReferenceLevel::Full) return;
  if (!state.ingredients.empty()) {
    key += '{';
    for (size_t i = 0; i < state.ingredients.size(); ++i) {
      if (i) key += ',';
      append_escaped(key, state.ingredients[i]);
    }
    key += '}';
  }
  if (!state.related.empty()) {
    key += '[';
    append_escaped(key, state.related);
    key += ']';
  }
}

}  // namespace

std::string state_key(const State& state, ReferenceLevel level) {
  std::string key;
  append_state_key(key, state, level);
  return key;
}

std::string object_key(const ObjectNode& node, ReferenceLevel level) {
  std::string key;
  append_escaped(key, node.label);
  if (level == ReferenceLevel::Label) return key;
  if (level == ReferenceLevel::Full) {  // the states are already sorted and unique: no copies to sort
    for (const State& state : node.states) {
      key += '|';
      append_state_key(key, state, level);
    }
    return key;
  }
  std::vector<std::string> states;
  states.reserve(node.states.size());
  for (const State& state : node.states) states.push_back(state_key(state, level));
  sort_unique(states);
  for (const std::string& state : states) {
    key += '|';
    key += state;
  }
  return key;
}

std::string unit_key(const FunctionalUnit& unit) {
  std::string key;
  append_escaped(key, unit.motion);
  key += '#';
  append_side(key, unit.inputs);
  key += '#';
  append_side(key, unit.outputs);
  return key;
}

bool satisfies(const ObjectNode& node, const ObjectNode& goal, ReferenceLevel level) {
  if (node.label != goal.label) return false;
  if (level == ReferenceLevel::Label) return true;
  for (const State& wanted : goal.states) {
    const std::string wanted_key = state_key(wanted, level);
    bool found = std::any_of(node.states.begin(), node.states.end(),
                             [&](const State& state) { return state_key(state, level) == wanted_key; });
    if (!found) return false;
  }
  return true;
}

}  // namespace foonkb
