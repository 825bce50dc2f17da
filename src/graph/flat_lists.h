// FlatLists: many short lists of 32-bit indices, one per key 0, 1, 2..., stored back to back in one
// vector. Walking a graph over such lists costs a cache miss or two per node where a vector per node
// (or Boost's edge lists) costs several, and building them costs no allocation per list.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace foonkb {

struct FlatLists {
  std::vector<uint32_t> offsets{0}, items;  // list k is items[offsets[k], offsets[k + 1])

  size_t size() const { return offsets.size() - 1; }
  std::span<const uint32_t> of(size_t key) const {
    return {items.data() + offsets[key], items.data() + offsets[key + 1]};
  }
  // Ends the list being built (the items pushed since the last call) as the next key's.
  void close_list() { offsets.push_back(static_cast<uint32_t>(items.size())); }
};

}  // namespace foonkb
