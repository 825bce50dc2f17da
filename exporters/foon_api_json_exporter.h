// FOON JSON in the reference's layout (foon_api's _saveFOON_json / _loadFOON_json):
//   {"functional_units": [{"input_nodes": [object...], "motion_node": motion, "output_nodes": [object...]}],
//    "source": ["link", ...]}
//   object: {"object_id": 227, "object_label": "heavy cream",
//            "object_states": [{"state_id": 65, "state_label": "in", "relative_object": "carton"}],
//            "ingredients": [...], "object_in_motion": "1", "has_portions": "False"[, "category_tag": "8"]}
//   motion: {"motion_id": "54", "motion_label": "pour", "start_time": "1:15", "end_time": "1:31"}
// The reference keeps ingredients on the object, not on a state: they are the union of the node's
// states' ingredients. "source" is written when the recipe has source links; "category_tag" (which
// the reference does not know and ignores) when set. Ids: foon_ids.h.
#pragma once

#include <ostream>

#include "src/model/foon.h"

namespace foonkb {

void write_foon_api_json(std::ostream& out, const Recipe& recipe, const NextFoonIds& next = {});

}  // namespace foonkb
