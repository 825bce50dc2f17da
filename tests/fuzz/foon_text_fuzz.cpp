// FOON text reader: any bytes are read or refused; what is read exports as FOON text that reads
// back to the same canonical units.
#include <sstream>

#include "exporters/foon_text_exporter.h"
#include "importers/foon_text.h"
#include "src/model/identity.h"
#include "src/model/input_text.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  fuzz::refusal_allowed([&] {
    ReadResult read = parse_foon_text(fuzz::text_of(data, size), "fuzz.txt", {.skip_bad_units = true});
    if (recipe_label_problem(read.recipe)) return;  // the store's merge refuses it
    std::ostringstream exported;
    write_foon_text(exported, read.recipe);
    const ReadResult again = parse_foon_text(exported.str(), "exported.txt");
    if (again.recipe.units.size() != read.recipe.units.size()) __builtin_trap();
    for (size_t i = 0; i < read.recipe.units.size(); ++i) {
      FunctionalUnit first = read.recipe.units[i].unit, second = again.recipe.units[i].unit;
      canonicalize(first);
      canonicalize(second);
      if (unit_key(first) != unit_key(second)) __builtin_trap();
    }
  });
  return 0;
}
