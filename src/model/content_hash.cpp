#include "src/model/content_hash.h"

#include <cstdint>

namespace foonkb {

std::string content_hash(std::string_view bytes) {
  uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis
  for (unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 1099511628211ull;  // FNV prime
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) text += kHex[(hash >> shift) & 0xf];
  return text;
}

}  // namespace foonkb
