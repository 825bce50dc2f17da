// StoredPlan: what a plan's source keeps in the knowledge base beside its units (the JSON of
// Source::details_json), so that the plan can be listed, re-planned in another kitchen and
// motion-planned again without its files: the kitchen it was planned in (name, file and hash),
// the planner, the step count and the date, the targets (scenes and target object states, the
// targets format) and the steps (the plan JSON format). plan_to_recipe writes it; a video ingest
// adds its own facts beside it.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "planner/task/environment.h"
#include "planner/task/plan.h"
#include "planner/task/targets.h"
#include "src/model/foon.h"

namespace foonkb::task {

class MotionLibrary;

struct StoredPlan {
  std::string recipe;       // the source's name
  std::string source_kind;  // "plan", "video"
  std::string kitchen, kitchen_file, kitchen_hash;
  std::string planner, model;
  std::string time;         // when it was planned (ISO 8601)
  size_t steps = 0;
  nlohmann::json targets;   // the targets document; null when the source kept none
  nlohmann::json plan;      // the plan document

  // "knowledge base recipe <name>": where the stored documents come from, in errors.
  std::string origin() const;
  // Throw Error(BadInput) naming the origin when the stored document does not read back.
  Targets read_targets(const MotionLibrary& library) const;
  Plan read_plan(const MotionLibrary& library) const;
};

// The content hash of the kitchen as the planner read it (Environment::to_json()), whatever the
// file's layout: the same kitchen, the same hash.
std::string kitchen_hash(const Environment& environment);

// The kitchen's name: the environment's "name", else its file's stem.
std::string kitchen_name(const Environment& environment);

// Writes the stored plan's facts into `details` (a JSON object), keeping its other keys.
void write_stored_plan(nlohmann::ordered_json& details, const StoredPlan& plan);

// The stored plan of a source; none when its details hold no plan (an imported FOON file).
std::optional<StoredPlan> read_stored_plan(const Source& source);

}  // namespace foonkb::task
