// The --json output of the query commands: values in the shape foonkb's own formats use
// (docs/formats.md, "Query output"), one JSON document on the standard output.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/model/foon.h"

namespace foonkb::cli {

using Json = nlohmann::ordered_json;

// {"label", "states": ["sliced", "on[plate]"]}: the states in the syntax of --state.
Json object_json(const ObjectNode& node);
// {"motion", "inputs": [{object..., "in_motion"}], "outputs": [...]}; a goal output has "category_tag".
Json unit_json(const FunctionalUnit& unit);
// The arguments of foonkb tree that name `goal`: --goal LABEL --state S ..., each one shell-quoted.
std::string goal_arguments(const ObjectNode& goal);
// Writes `document` and a newline to the standard output.
void print_json(const Json& document);

}  // namespace foonkb::cli
