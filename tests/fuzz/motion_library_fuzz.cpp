// Motion libraries (--library): any bytes are a library or a refusal; a library it reads answers
// the look-ups the planners make of it.
#include "planner/task/motion_library.h"
#include "src/model/input_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::refusal_allowed([&] {
    const auto library = task::MotionLibrary::parse(parse_json(fuzz::text_of(data, size), "fuzz.json"), "fuzz.json");
    for (const task::Motion& motion : library.motions()) {
      if (library.find_motion(motion.name) == nullptr) __builtin_trap();
      for (const task::Variable& variable : motion.variables)
        if (motion.variable_index(variable.name) < 0) __builtin_trap();
    }
  });
  return 0;
}
