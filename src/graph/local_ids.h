// LocalIds: universe index -> dense local id (0, 1, 2... in the order keys arrive), by open
// addressing. A query touches a small part of the universe; numbering that part densely lets it keep
// per-node state in plain vectors, and a node-based hash map costs cache misses per lookup.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace foonkb {

class LocalIds {
 public:
  // The id of `key` and whether it was new: a new key gets the next id.
  std::pair<uint32_t, bool> emplace(size_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Slot& slot = slots_[position(key)];
    if (slot.key != kEmpty) return {slot.id, false};
    slot = {static_cast<uint32_t>(key), size_};
    return {size_++, true};
  }
  std::optional<uint32_t> find(size_t key) const {
    if (slots_.empty()) return std::nullopt;
    const Slot& slot = slots_[position(key)];
    if (slot.key == kEmpty) return std::nullopt;
    return slot.id;
  }

 private:
  static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();  // universe indices are below it (UniverseGraph checks)
  struct Slot {
    uint32_t key = kEmpty, id = 0;
  };
  // Where `key` is, or the empty slot where it would go (Fibonacci hashing, linear probing).
  size_t position(size_t key) const {
    const size_t mask = slots_.size() - 1;
    size_t at = (key * 0x9E3779B97F4A7C15ull) >> shift_;
    while (slots_[at].key != kEmpty && slots_[at].key != key) at = (at + 1) & mask;
    return at;
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    shift_ = 64 - std::countr_zero(slots_.size());
    for (const Slot& slot : old)
      if (slot.key != kEmpty) slots_[position(slot.key)] = slot;
  }

  std::vector<Slot> slots_;
  int shift_ = 64;
  uint32_t size_ = 0;
};

}  // namespace foonkb
