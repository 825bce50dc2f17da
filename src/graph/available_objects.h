// AvailableObjects: the object nodes a robot has at hand before it starts (its kitchen), as a set
// over one UniverseGraph: where a retrieval may start from.
// A kitchen file is JSON (format in docs/formats.md; example data/kitchens/sandwich_kitchen.json):
//   {"objects": [{"label": "bread", "states": ["sliced", "on[plate]"]},
//                {"label": "jar", "states": [{"state": "contains", "ingredients": ["jelly"]}]}]}
// (a bare list of objects is accepted too). A state is a string in the state syntax of the CLI,
// `label`, `label{a, b}` (ingredients) or `label[related]`, or an object {"state","ingredients","related"}.
// An item is the object node with exactly that label and set of states (full identity); items the
// universe does not hold are kept as unknown, since no unit can use them.
#pragma once

#include <filesystem>
#include <vector>

#include "src/graph/universe_graph.h"
#include "src/model/foon.h"

namespace foonkb {

// Reads a kitchen file's items (canonical). Throws Error(NotFound) when it cannot be read, Error(BadInput)
// naming the file and JSON path when it is malformed.
std::vector<ObjectNode> read_kitchen_file(const std::filesystem::path& path);

class AvailableObjects {
 public:
  // The items, resolved against the graph's universe.
  AvailableObjects(const UniverseGraph& graph, const std::vector<ObjectNode>& items);
  // What the recipes start from: every object node that some recipe uses before an earlier unit of
  // the same recipe made it (recipes walked in source order).
  static AvailableObjects recipe_starts(const UniverseGraph& graph);

  bool has(size_t object) const { return available_[object] != 0; }
  const std::vector<size_t>& objects() const { return objects_; }       // ascending
  const std::vector<ObjectNode>& unknown() const { return unknown_; }  // items not in the universe

 private:
  explicit AvailableObjects(size_t object_count) : available_(object_count, 0) {}
  void add(size_t object);

  std::vector<char> available_;  // per object index of the universe
  std::vector<size_t> objects_;
  std::vector<ObjectNode> unknown_;
};

}  // namespace foonkb
