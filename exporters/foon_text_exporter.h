// FOON .txt writer, in the dataset's exact format, one unit after another, each closed by `//`:
//   O<id>\t<object>\t<in motion 0|1>[\t<category tag>]
//   S<id>\t<state>[\t{a, b}][\t[related]]
//   M<id>\t<motion>\t<start>\t<end>
// Ids are the values' foon_id; where one is -1, every value of that label gets one stable id (the
// label's first known id in the recipe, else the next free id after the largest known one, in order
// of first appearance). A time not known is written `Assumed`, as the dataset does.
#pragma once

#include <ostream>

#include "src/model/foon.h"

namespace foonkb {

void write_foon_text(std::ostream& out, const Recipe& recipe);

}  // namespace foonkb
