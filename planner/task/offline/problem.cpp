#include "planner/task/offline/problem.h"

namespace foonkb::task::offline {
namespace {

std::vector<EntityId> hands_of(const World& world) {
  std::vector<EntityId> hands;
  for (EntityId id = 0; id < world.entities().size(); ++id)
    if (world.entities()[id].kind == EntityKind::Hand) hands.push_back(id);
  return hands;
}

}  // namespace

Problem::Problem(const World& world, const Targets& targets, PlannerSettings settings)
    : world(world),
      targets(targets),
      settings(settings),
      premises(check_premises(world)),
      relaxation(world, premises, projected_attributes(world, targets, premises)),
      hands(hands_of(world)),
      scenes(compile_targets(world, targets, relaxation, premises)),
      successors(world),
      heuristic(premises) {}

}  // namespace foonkb::task::offline
