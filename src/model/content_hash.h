// content_hash: the identity of a source's bytes, "fnv1a64:" and 16 hex digits (FNV-1a, 64 bit).
// Same kind and same hash = same source, so importing a file again adds nothing.
#pragma once

#include <string>
#include <string_view>

namespace foonkb {

std::string content_hash(std::string_view bytes);

}  // namespace foonkb
