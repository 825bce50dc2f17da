#include "planner/task/offline/state_registry.h"

#include <algorithm>

namespace foonkb::task::offline {
namespace {

uint64_t hash_values(const uint16_t* values, size_t count, uint32_t scene) {
  uint64_t hash = 1469598103934665603ull ^ scene;
  for (size_t i = 0; i < count; ++i) {
    hash ^= values[i];
    hash *= 1099511628211ull;
  }
  // Multiplying only carries low bits upwards, and the table takes the low bits: mix them all.
  hash ^= hash >> 33;
  hash *= 0xff51afd7ed558ccdull;
  hash ^= hash >> 33;
  hash *= 0xc4ceb9fe1a85ec53ull;
  return hash ^ (hash >> 33);
}

}  // namespace

uint32_t& StateRegistry::slot(const uint16_t* values, uint32_t scene) {
  const size_t mask = table_.size() - 1;
  for (size_t at = hash_values(values, width_, scene) & mask;; at = (at + 1) & mask) {
    uint32_t& entry = table_[at];
    if (entry == 0) return entry;
    if (nodes_[entry - 1].scene == scene && std::equal(values, values + width_, this->values(entry - 1))) return entry;
  }
}

uint32_t StateRegistry::add(uint32_t& slot, const uint16_t* values, const Node& node) {
  arena_.insert(arena_.end(), values, values + width_);
  nodes_.push_back(node);
  slot = static_cast<uint32_t>(nodes_.size());
  if (nodes_.size() * 2 > table_.size()) grow();
  return static_cast<uint32_t>(nodes_.size() - 1);
}

void StateRegistry::grow() {
  std::vector<uint32_t> old(table_.size() * 2, 0);
  table_.swap(old);
  for (uint32_t entry : old)
    if (entry) slot(values(entry - 1), nodes_[entry - 1].scene) = entry;
}

}  // namespace foonkb::task::offline
