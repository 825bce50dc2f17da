#include "app/pipeline/stored_plans.h"

#include <optional>
#include <string>

#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::pipeline {

task::StoredPlan find_stored_plan(const std::filesystem::path& database, std::string_view recipe,
                                  std::string_view kitchen_hash) {
  const std::string name(recipe);
  // Store::open would create a missing file: a look-up that fails must leave no database behind.
  if (!Store::exists(database))
    throw Error(ErrorKind::NotFound, "no recipe '" + name + "': the knowledge base does not exist", {database.string()});
  const std::vector<SourceRecord> sources = Store::open(database).sources(recipe);
  if (sources.empty())
    throw Error(ErrorKind::NotFound, "no recipe '" + name + "' in the knowledge base (foonkb plans lists the stored plans)",
                {database.string()});
  std::optional<task::StoredPlan> newest, newest_in_kitchen;
  for (const SourceRecord& record : sources)
    if (std::optional<task::StoredPlan> plan = task::read_stored_plan(record.source)) {
      if (!kitchen_hash.empty() && plan->kitchen_hash == kitchen_hash) newest_in_kitchen = plan;
      newest = std::move(plan);
    }
  if (newest_in_kitchen) return *newest_in_kitchen;
  if (newest) return *newest;
  throw Error(ErrorKind::BadInput,
              "recipe '" + name + "' is a " + sources.back().source.kind +
                  " source with no stored plan or targets: only a planned or ingested recipe can be re-planned or moved",
              {database.string()});
}

}  // namespace foonkb::pipeline
