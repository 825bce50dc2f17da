// foonkb plans: one line per stored plan (a plan's or a video's source that keeps its targets and
// steps): recipe, kitchen, planner, steps, source kind, date; or the same as a JSON array.
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "planner/task/stored_plan.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

void print_plans(const std::filesystem::path& database, bool as_json) {
  nlohmann::ordered_json listed = nlohmann::ordered_json::array();
  for (const SourceRecord& record : Store::open(database).sources()) {
    const std::optional<task::StoredPlan> plan = task::read_stored_plan(record.source);
    if (!plan) continue;
    const std::string planner = plan->model.empty() ? plan->planner : plan->planner + " " + plan->model;
    const std::string& date = plan->time.empty() ? record.imported_at : plan->time;
    if (as_json) {
      listed.push_back({{"recipe", plan->recipe}, {"kitchen", plan->kitchen}, {"planner", plan->planner},
                        {"model", plan->model}, {"steps", plan->steps}, {"source", plan->source_kind},
                        {"date", date}, {"source_id", record.id}});
      continue;
    }
    std::cout << plan->recipe << "\t" << plan->kitchen << "\t" << planner << "\t" << plan->steps << " steps\t"
              << plan->source_kind << "\t" << date << "\n";
  }
  if (as_json) std::cout << listed.dump(2) << "\n";
}

}  // namespace

void add_plans_command(CLI::App& app, const GlobalOptions& global) {
  auto as_json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "plans", "List the stored plans: recipe, kitchen, planner, steps, source kind, date (tab-separated)");
  command->add_flag("--json", *as_json, "a JSON array instead");
  command->callback([as_json, &global] { print_plans(global.existing_database(), *as_json); });
}

}  // namespace foonkb::cli
