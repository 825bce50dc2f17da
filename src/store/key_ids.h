// KeyIds: canonical key -> row id, the merge's cache of one table. An open-addressing table of
// (hash, id, key) slots whose keys live in one growing arena: a lookup is one probe sequence over
// a flat array plus one comparison, and adding a key allocates nothing per key. (A node-based
// std::unordered_map<std::string, int64_t> spends most of its time on cache misses and malloc
// at x1000: 2.8 M object keys, 1.6 M unit keys.)
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foonkb {

class KeyIds {
 public:
  std::optional<int64_t> find(std::string_view key) const {
    if (slots_.empty()) return std::nullopt;
    const uint64_t hash = hash_of(key);
    for (size_t at = hash & mask(); slots_[at].hash != 0; at = (at + 1) & mask())
      if (slots_[at].hash == hash && key_at(slots_[at]) == key) return slots_[at].id;
    return std::nullopt;
  }

  // Adds `key`, which must not be in the table yet.
  void insert(std::string_view key, int64_t id);

  void clear();
  bool empty() const { return size_ == 0; }

 private:
  struct Slot {
    uint64_t hash = 0;  // 0: empty (hash_of never returns 0)
    int64_t id = 0;
    size_t offset = 0;  // the key is arena_[offset, offset + length)
    size_t length = 0;
  };

  static uint64_t hash_of(std::string_view key) {
    const uint64_t hash = std::hash<std::string_view>{}(key);
    return hash == 0 ? 1 : hash;
  }
  size_t mask() const { return slots_.size() - 1; }
  std::string_view key_at(const Slot& slot) const { return std::string_view(arena_).substr(slot.offset, slot.length); }
  void place(const Slot& slot);
  void grow();

  std::vector<Slot> slots_;  // a power of two, at most 3/4 full
  std::string arena_;
  size_t size_ = 0;
};

}  // namespace foonkb
