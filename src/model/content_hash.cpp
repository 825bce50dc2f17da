#include "src/model/content_hash.h"

namespace foonkb {

void ContentHasher::update(std::string_view bytes) {
  for (unsigned char byte : bytes) {
    hash_ ^= byte;
    hash_ *= 1099511628211ull;  // FNV prime
  }
}

std::string ContentHasher::text() const {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) text += kHex[(hash_ >> shift) & 0xf];
  return text;
}

std::string content_hash(std::string_view bytes) {
  ContentHasher hasher;
  hasher.update(bytes);
  return hasher.text();
}

}  // namespace foonkb
