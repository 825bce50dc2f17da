// OpenList: the A* frontier, least f first; among equal f the least h, then the least future cost
// (end states closer to the later targets), then the earliest pushed. A node pushed again with a
// shorter way leaves its older entries behind, which the search skips.
#pragma once

#include <cstdint>
#include <queue>

namespace foonkb::task::offline {

class OpenList {
 public:
  struct Entry {
    unsigned f = 0, h = 0, future = 0;
    uint32_t order = 0, node = 0;
    bool operator<(const Entry& other) const {  // priority_queue pops the largest: invert
      if (f != other.f) return f > other.f;
      if (h != other.h) return h > other.h;
      if (future != other.future) return future > other.future;
      return order > other.order;
    }
  };

  void push(unsigned f, unsigned h, unsigned future, uint32_t node) { queue_.push(Entry{f, h, future, order_++, node}); }
  bool empty() const { return queue_.empty(); }
  Entry pop() {
    const Entry top = queue_.top();
    queue_.pop();
    return top;
  }

 private:
  std::priority_queue<Entry> queue_;
  uint32_t order_ = 0;
};

}  // namespace foonkb::task::offline
