// FOON .txt writer, in the dataset's exact format, as the reference loader (foon_api's
// _constructFOON) reads it: the recipe's "# Source:<TAB>link" lines and a "//", then one unit after
// another, each closed by `//`:
//   O<id>\t<object>\t<in motion 0|1>[\t<category tag>]
//   S<id>\t<state>[\t{a,b}][\t[related]]
//   M<id>\t<motion>\t<start>\t<end>
// Ingredients are joined by a bare comma, as the dataset writes them (the reference splits on the
// comma without trimming). Ids: foon_ids.h. A time not known is written `Assumed`, as the dataset does.
#pragma once

#include <ostream>

#include "src/model/foon.h"

namespace foonkb {

void write_foon_text(std::ostream& out, const Recipe& recipe, const NextFoonIds& next = {});

}  // namespace foonkb
