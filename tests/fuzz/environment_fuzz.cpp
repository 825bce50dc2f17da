// Environment (--env): any bytes are a kitchen or a refusal, and a kitchen it reads writes out
// (to_json, as stored plans hash it) as a document it reads again to the same kitchen.
#include "planner/task/environment.h"
#include "src/model/input_file.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/shipped_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  const task::MotionLibrary& library = fuzz::shipped_library();
  fuzz::refusal_allowed([&] {
    const auto kitchen = task::Environment::parse(parse_json(fuzz::text_of(data, size), "fuzz.json"), "fuzz.json", library);
    const nlohmann::json written = kitchen.to_json();
    if (task::Environment::parse(written, "written.json", library).to_json() != written) __builtin_trap();
  });
  return 0;
}
