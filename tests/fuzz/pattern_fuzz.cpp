// The linear pattern matcher: the bytes before the first NUL are a pattern, the rest a text. Any
// pattern compiles or is refused with std::invalid_argument; a search always ends.
#include <stdexcept>

#include "src/model/pattern.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = foonkb::fuzz::text_of(data, size);
  const size_t split = input.find('\0');
  try {
    const foonkb::Pattern pattern(input.substr(0, split));
    pattern.search(split == std::string_view::npos ? std::string_view() : input.substr(split + 1));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
