// FOON JSON writer: a list of units, as the LLM task-tree work on FOON writes them, made lossless:
//   [{"input_nodes": [{"label": "bread", "states": [{"state": "on", "ingredients": [], "related": "plate"}],
//                      "in_motion": true}],
//     "motion_node": "pick-and-place",
//     "output_nodes": [{"label": "sandwich", "states": [...], "category_tag": "4"}]}]
// "in_motion" is written when true, "category_tag" when set, and the dataset ids ("foon_id" of a
// node or state, "motion_foon_id" of a unit) when known; importers/foon_json.h reads it back.
#pragma once

#include <ostream>

#include "src/model/foon.h"

namespace foonkb {

void write_foon_json(std::ostream& out, const Recipe& recipe);

}  // namespace foonkb
