// Helpers the store's reads share: a dense row-id index and the decoding of common columns.
// Private to src/store.
#pragma once

#include <cstdint>
#include <vector>

#include "src/model/foon.h"
#include "src/store/connection.h"

namespace foonkb {

// Row id -> index into a dense vector. Row ids are dense (nothing is deleted), so a vector is
// the fast map; an id never seen maps to kMissing.
class DenseIndex {
 public:
  static constexpr size_t kMissing = static_cast<size_t>(-1);
  void add(int64_t id, size_t index) {
    if (static_cast<size_t>(id) >= slots_.size()) slots_.resize(static_cast<size_t>(id) + 1, kMissing);
    slots_[static_cast<size_t>(id)] = index;
  }
  size_t operator[](int64_t id) const {
    return id >= 0 && static_cast<size_t>(id) < slots_.size() ? slots_[static_cast<size_t>(id)] : kMissing;
  }

 private:
  std::vector<size_t> slots_;
};

inline int foon_id_of(const db::Statement& row, int column) {
  return row.is_null(column) ? -1 : static_cast<int>(row.integer(column));
}

inline State state_from_row(const db::Statement& row) {  // columns: id, label, foon_id, related
  State state;
  state.label = row.text(1);
  state.foon_id = foon_id_of(row, 2);
  state.related = row.text(3);
  return state;
}

}  // namespace foonkb
