// StateRegistry: each (world state, scenes reached) a search generates, stored once with the best
// way to it found so far. States live in one arena of values; an open-addressing table finds them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "planner/task/world.h"

namespace foonkb::task::offline {

class StateRegistry {
 public:
  static constexpr uint32_t kNoParent = std::numeric_limits<uint32_t>::max();
  struct Node {
    uint32_t parent = kNoParent;
    uint16_t g = 0;
    uint16_t scene = 0;  // scenes reached (index into the compiled scenes)
    bool closed = false;
    Action action;  // the step from the parent
  };

  explicit StateRegistry(size_t width) : width_(width), table_(1 << 12, 0) {}

  // The slot of (values, scene): its node's id + 1, or 0 when it has none yet.
  uint32_t& slot(const uint16_t* values, uint32_t scene);
  // Stores a new node in its empty slot (from slot()); returns its id.
  uint32_t add(uint32_t& slot, const uint16_t* values, const Node& node);

  Node& node(uint32_t id) { return nodes_[id]; }
  const Node& node(uint32_t id) const { return nodes_[id]; }
  const uint16_t* values(uint32_t id) const { return arena_.data() + size_t(id) * width_; }
  size_t size() const { return nodes_.size(); }
  bool empty() const { return nodes_.empty(); }

 private:
  void grow();

  size_t width_;
  std::vector<uint16_t> arena_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> table_;
};

}  // namespace foonkb::task::offline
