// The one JSON reader (parse_json): any bytes are a document within the limits or a refusal.
#include "src/model/input_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foonkb::fuzz::refusal_allowed([&] { foonkb::parse_json(foonkb::fuzz::text_of(data, size), "fuzz.json"); });
  return 0;
}
