// Small recipes and universes built in memory for the graph, store, export and CLI tests, written in
// the state syntax: an object is "label | state | state", e.g. "bread | sliced | on[plate]"; a leading
// '*' marks it in motion.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "src/graph/task_tree.h"
#include "src/graph/unit_values.h"
#include "src/model/foon.h"
#include "src/model/universe.h"

namespace foonkb::test {

// The canonical object node of "label | state | ...".
ObjectNode object(const std::string& text);

// A unit side: one object per text, in motion when the text starts with '*'.
std::vector<UnitObject> side(const std::vector<std::string>& texts);

UnitOccurrence unit(const std::string& motion, const std::vector<std::string>& inputs,
                    const std::vector<std::string>& outputs);

// A recipe of source kind "test", its units at positions 0, 1, ...
Recipe recipe(const std::string& name, std::vector<UnitOccurrence> units);

// The canonical key of each unit occurrence, in source order: two recipes with equal lists hold the
// same units in the same order.
std::vector<std::string> unit_keys(const Recipe& recipe);

// The canonical keys of a universe's object nodes and units: universes with equal keys hold the same
// knowledge, whatever their ids and order.
struct UniverseKeys {
  std::set<std::string> objects, units;
  bool operator==(const UniverseKeys&) const = default;
};
UniverseKeys universe_keys(const Universe& universe);

// The index in `universe.objects` of the object "label | state | ..."; throws when there is none.
size_t index_of(const Universe& universe, const std::string& text);

// An independent check of a tree: replays its units from the kitchen; true when every input is
// available when its unit runs and the goal is made.
bool executable(const Universe& universe, const std::vector<size_t>& kitchen, const TaskTree& tree);

std::set<size_t> distinct(const std::vector<size_t>& units);

}  // namespace foonkb::test
