// Grounding maps (--grounding): any bytes are a map or a refusal; a map it reads grounds motion,
// state and object labels by its entries and rules without failing.
#include "planner/task/grounding.h"
#include "src/model/input_file.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/shipped_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::refusal_allowed([&] {
    const auto map = task::GroundingMap::parse(parse_json(fuzz::text_of(data, size), "fuzz.json"), "fuzz.json",
                                               fuzz::shipped_library());
    for (const char* label : {"cut", "cut open", "pick and place", "stir*", "sear and slice", ""}) map.ground_motion(label);
    for (const State& state : {State{"sliced"}, State{"in", {}, "bowl"}, State{"contains", {"salt", "water"}},
                               State{"partly cooked"}, State{"off (ready)"}, State{""}})
      map.ground_state(state);
    for (const char* label : {"skillet", "pans", ""}) {
      map.canonical_object(label);
      map.object_synonyms(label);
    }
  });
  return 0;
}
