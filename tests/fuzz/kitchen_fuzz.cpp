// Kitchen files (tree --kitchen: the object nodes at hand): any bytes are a list of canonical
// object nodes or a refusal.
#include "src/graph/available_objects.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::with_file(fuzz::text_of(data, size), ".json", [](const std::filesystem::path& file) {
    fuzz::refusal_allowed([&] { read_kitchen_file(file); });
  });
  return 0;
}
