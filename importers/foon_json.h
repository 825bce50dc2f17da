// FOON JSON recipes (.json), the form of the LLM task-tree work on FOON: a list of units
//   {"input_nodes": [node...], "motion_node": "label", "output_nodes": [node...]}
// (or an object whose "units" holds that list). A node is
//   {"label", "states": [...], "ingredients": [...], "container", "in_motion", "category_tag"}.
// A unit may carry "motion_foon_id". States are strings (plain form) or
// {"state", "ingredients", "related", "foon_id"} objects (lossless form,
// as the exporter writes them). In the plain form a state cannot carry its own ingredients or
// related object, so the node's "ingredients" go to its "contains" state and its "container"
// becomes an "in[container]" state (each state created when missing); in the lossless form the
// node-level fields are redundant and ignored. in_motion defaults to false.
// A document in the reference's layout (an object with "functional_units") is read as
// importers/foon_api_json.h says.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "importers/recipe_reader.h"

namespace foonkb {

// Source: kind "foon-json", name = file stem, content hash of the bytes.
ReadResult read_foon_json(const std::filesystem::path& path, const ReadOptions& options = {});

// Parses `bytes`; `file` names the input in messages (with the JSON path of the bad field).
ReadResult parse_foon_json(std::string_view bytes, const std::string& file, const ReadOptions& options = {});

}  // namespace foonkb
