// foonkb kitchen: a robot kitchen for a dish: the task tree's leaf objects laid out in the storage
// regions of the shipped kitchen, with default geometry per object class.
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/terminal_progress.h"
#include "app/pipeline/kitchen_for_tree.h"

namespace foonkb::cli {
namespace {

void run(const pipeline::KitchenRequest& request, const GlobalOptions& global) {
  TerminalProgress progress;
  const pipeline::KitchenReport report = pipeline::generate_kitchen(request, global.database_path(), progress);
  const task::Environment& kitchen = report.kitchen.environment;
  std::cout << kitchen.name << ": " << kitchen.objects.size() << " objects for " << report.tree.units.size()
            << " units\n";
  for (const task::EnvironmentObject& object : kitchen.objects)
    std::cout << "  " << object.name << " (" << task::kind_name(object.kind) << ") on " << object.place << "\n";
  for (const std::string& note : report.kitchen.notes) std::cout << "note: " << note << "\n";
  std::cout << "wrote: " << request.out.string() << "\n";
}

}  // namespace

void add_kitchen_command(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<pipeline::KitchenRequest>();
  CLI::App* command = app.add_subcommand("kitchen", helper_summary("kitchen"));
  command->add_option("--goal", request->dish.goal, "Object label of the dish, e.g. sandwich")->required();
  command->add_option("--state", request->dish.states, "A state the dish must have (repeatable)");
  command->add_option("--out", request->out, "environment JSON to write")->required();
  command->add_option("--strategy", request->dish.strategy, "greedy or optimal tree retrieval")
      ->check(CLI::IsMember({"greedy", "optimal"}))
      ->capture_default_str();
  command->add_option("--costs", request->dish.costs, "JSON file of per-motion unit costs (default: 1 per unit)");
  command->add_option("--level", request->dish.level, "Reference level the goal is matched at: 2 or 3")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  command->add_option("--base", request->base, "the robot kitchen whose regions, hands and fixtures are kept "
                                                "(default data/environments/dual_ur3e.json)");
  command->add_option("--library", request->library, "motion library JSON (default data/motion_library.json)");
  command->add_option("--grounding", request->grounding, "grounding map JSON (default data/grounding.json)");
  command->add_option("--robot", request->robot, "robot JSON: where the arms stand (default data/robot/dual_ur3e.json)");
  command->add_option("--classes", request->classes, "object class table (default data/object_geometry.json)");
  command->callback([request, &global] { run(*request, global); });
}

}  // namespace foonkb::cli
