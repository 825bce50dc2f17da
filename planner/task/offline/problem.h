// Problem: everything the offline planner compiles once from a world and its targets, read by the
// searches and modes of every plan() call. It refers to the world and the targets, which must
// outlive it.
#pragma once

#include <vector>

#include "planner/task/offline/compiled_targets.h"
#include "planner/task/offline/heuristics.h"
#include "planner/task/offline/library_premises.h"
#include "planner/task/offline/relaxation.h"
#include "planner/task/offline/successors.h"
#include "planner/task/offline_planner.h"

namespace foonkb::task::offline {

struct Problem {
  // Throws Error(BadInput) as compile_targets() does.
  Problem(const World& world, const Targets& targets, PlannerSettings settings);
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;

  const World& world;
  const Targets& targets;
  const PlannerSettings settings;
  const LibraryPremises premises;
  Relaxation relaxation;
  std::vector<EntityId> hands;  // in entity order
  std::vector<CompiledScene> scenes;  // relevant scenes with targets, in order
  SuccessorGenerator successors;
  MaxEvaluator heuristic;
};

}  // namespace foonkb::task::offline
