// BusyWait: how a connection waits when another process holds the universe's write lock. SQLite
// retries for up to `limit`; `notice` (when set) is told once, as the wait begins, so that a person
// sees why nothing moves.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace foonkb {

struct BusyWait {
  std::chrono::milliseconds limit{60'000};
  std::function<void(const std::string& message)> notice;
};

}  // namespace foonkb
