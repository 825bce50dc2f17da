// The state syntax of the command line and the kitchen files: `sliced`, `contains{peanut butter, jelly}`,
// `on[plate]`, `contains{rice}[bowl]`; an object node is written as its label followed by its states.
#pragma once

#include <string>
#include <string_view>

#include "src/model/error.h"
#include "src/model/foon.h"

namespace foonkb {

// Parses one state (canonical); throws Error(BadInput) with `where` on malformed text.
State parse_state(std::string_view text, const Location& where = {});

std::string state_text(const State& state);          // "contains{jelly, peanut butter}"
std::string object_text(const ObjectNode& node);      // "bread sliced contains{jelly} on[plate]"

}  // namespace foonkb
