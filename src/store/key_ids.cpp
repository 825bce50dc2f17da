#include "src/store/key_ids.h"

namespace foonkb {

void KeyIds::insert(std::string_view key, int64_t id) {
  if ((size_ + 1) * 4 > slots_.size() * 3) grow();
  Slot slot{hash_of(key), id, arena_.size(), key.size()};
  arena_.append(key);
  place(slot);
  ++size_;
}

void KeyIds::place(const Slot& slot) {
  size_t at = slot.hash & mask();
  while (slots_[at].hash != 0) at = (at + 1) & mask();
  slots_[at] = slot;
}

void KeyIds::grow() {
  std::vector<Slot> old(slots_.empty() ? 64 : slots_.size() * 2);
  old.swap(slots_);
  for (const Slot& slot : old)
    if (slot.hash != 0) place(slot);
}

void KeyIds::clear() {
  std::vector<Slot>().swap(slots_);
  std::string().swap(arena_);
  size_ = 0;
}

}  // namespace foonkb
