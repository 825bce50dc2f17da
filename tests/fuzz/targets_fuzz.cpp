// Targets (--targets, targets.json): any bytes are a recipe's scene targets or a refusal, and
// targets it reads write out (to_json, as the video importer writes them) as a document it reads
// again to the same targets.
#include "planner/task/targets.h"
#include "src/model/input_file.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/shipped_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  const task::MotionLibrary& library = fuzz::shipped_library();
  fuzz::refusal_allowed([&] {
    const auto targets = task::Targets::parse(parse_json(fuzz::text_of(data, size), "fuzz.json"), "fuzz.json", library);
    const nlohmann::json written = targets.to_json();
    if (task::Targets::parse(written, "written.json", library).to_json() != written) __builtin_trap();
  });
  return 0;
}
