// FOON JSON reader: any bytes are read or refused; every label it keeps passes the label rules.
#include "importers/foon_json.h"
#include "src/model/input_text.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::refusal_allowed([&] {
    const ReadResult read = parse_foon_json(fuzz::text_of(data, size), "fuzz.json", {.skip_bad_units = true});
    if (recipe_label_problem(read.recipe)) __builtin_trap();
  });
  return 0;
}
