// FOON JSON in the reference's layout (the one exporters/foon_api_json_exporter.h writes), read by
// parse_foon_json when the document is an object with "functional_units". Ids become the values'
// foon_id; a node's "ingredients" go to its "contains" state (created when missing), as in the plain
// form of foonkb's own JSON; "source" becomes the source's links. Unknown keys are refused with
// their JSON path; the reference's "has_portions", "robot_type" and "weight_success" are accepted
// and not kept.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "importers/recipe_reader.h"

namespace foonkb {

ReadResult parse_foon_api_json(const nlohmann::json& document, const std::string& file, const ReadOptions& options);

}  // namespace foonkb
