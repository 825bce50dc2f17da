// The state syntax of the command line and the kitchen files: `sliced`, `contains{peanut butter, jelly}`,
// `on[plate]`, `contains{rice}[bowl]`; an object node is written as its label followed by its states.
#pragma once

#include <string>
#include <string_view>

#include <vector>

#include "src/graph/task_tree.h"
#include "src/model/error.h"
#include "src/model/foon.h"

namespace foonkb {

// Parses one state (canonical); throws Error(BadInput) with `where` on malformed text.
State parse_state(std::string_view text, const Location& where = {});

// The goal a command names: an object label, its states in this syntax, the reference level it is
// matched at (2 or 3). Error(Usage) for an empty label or a state that does not parse.
Goal parse_goal(std::string_view label, const std::vector<std::string>& states, int level);

std::string state_text(const State& state);          // "contains{jelly, peanut butter}"
std::string object_text(const ObjectNode& node);      // "bread sliced contains{jelly} on[plate]"

}  // namespace foonkb
