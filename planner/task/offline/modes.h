// Modes: how plan() combines searches (PlannerSettings::Mode). Shortest: the Lookahead plan, its
// rests shortened, then the proof; Lookahead: scene by scene with the dead-end test and
// backtracking; Joint: one A* through every scene; Greedy: scene by scene, no lookahead.
#pragma once

#include <cstddef>

#include "planner/task/offline_planner.h"

namespace foonkb::task::offline {

struct Problem;

// From `start` with the targets scenes before `first_scene` (index into Targets::scenes) done.
PlanResult plan_in_mode(const Problem& problem, const WorldState& start, size_t first_scene);

}  // namespace foonkb::task::offline
