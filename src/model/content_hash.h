// content_hash: the identity of a source's bytes, "fnv1a64:" and 16 hex digits (FNV-1a, 64 bit).
// Same kind and same hash = same source, so importing a file again adds nothing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace foonkb {

// The same hash fed piece by piece, for bytes too large to hold at once (a video).
class ContentHasher {
 public:
  void update(std::string_view bytes);
  std::string text() const;  // "fnv1a64:<16 hex digits>" of everything fed so far

 private:
  uint64_t hash_ = 14695981039346656037ull;  // FNV-1a offset basis
};

std::string content_hash(std::string_view bytes);

}  // namespace foonkb
