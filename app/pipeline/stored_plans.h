// The plans the knowledge base keeps (task::StoredPlan in a plan's or a video's source), found again
// by their recipe name: to re-plan a recipe in another kitchen or to motion-plan a stored plan.
#pragma once

#include <filesystem>
#include <string_view>

#include "planner/task/stored_plan.h"

namespace foonkb::pipeline {

// The newest stored plan of `recipe`; when `kitchen_hash` is given and one of them was planned in
// that kitchen, the newest of those. The database is only read, and never created.
// Throws Error: NotFound naming the recipe when the knowledge base (or the database) has no source
// of that name; BadInput when its sources keep no plan (an imported FOON file has no targets).
task::StoredPlan find_stored_plan(const std::filesystem::path& database, std::string_view recipe,
                                  std::string_view kitchen_hash = {});

}  // namespace foonkb::pipeline
