// Identity of FOON values: the one place where labels are normalised and canonical keys made.
// Two object nodes are one node iff their keys are equal (same label, same set of states, each
// state's ingredients compared as a set); two units are one unit iff same motion and the same
// input and output sets, in-motion flags included. The store's unique indexes hold these keys.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "src/model/foon.h"

namespace foonkb {

// Trimmed, inner whitespace collapsed to one space, ASCII letters lower-cased.
std::string normalize_label(std::string_view text);

// Every object label a recipe names, its states' related objects and ingredients included, normalised.
std::set<std::string> object_labels(const Recipe& recipe);

// Normalises every label of the value and sorts its sets, so that equal values are equal fields.
void canonicalize(State& state);
void canonicalize(ObjectNode& node);
void canonicalize(FunctionalUnit& unit);

// How much of an object node a goal must match (FOON's reference levels).
enum class ReferenceLevel {
  Label = 1,   // object label only
  States = 2,  // label and state labels
  Full = 3,    // label and full states (ingredients, related object)
};

// Canonical keys. They are injective: separators inside labels are escaped.
// The arguments must be canonicalized.
std::string state_key(const State& state, ReferenceLevel level = ReferenceLevel::Full);
std::string object_key(const ObjectNode& node, ReferenceLevel level = ReferenceLevel::Full);
std::string unit_key(const FunctionalUnit& unit);

// Does `node` satisfy `goal` at `level`? Both canonicalized. At level 2 and 3 the goal's states
// must all be present in the node; the node may have more.
bool satisfies(const ObjectNode& node, const ObjectNode& goal, ReferenceLevel level);

}  // namespace foonkb
