// Cost files (tree --costs, cook --costs): any bytes are a cost table or a refusal, and every cost
// of a table it reads is finite and non-negative, as the retrieval's bounds assume.
#include <cmath>

#include "src/graph/unit_costs.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::with_file(fuzz::text_of(data, size), ".json", [](const std::filesystem::path& file) {
    fuzz::refusal_allowed([&] {
      const UnitCosts costs = UnitCosts::read_file(file);
      if (!std::isfinite(costs.least()) || costs.least() < 0) __builtin_trap();
    });
  });
  return 0;
}
