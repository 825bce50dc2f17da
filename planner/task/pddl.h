// The robot's planning problem as PDDL (docs/formats.md, "PDDL"), for Fast Downward, VAL and other
// planners: the domain from the motion library alone, the problem from a kitchen and its targets.
// Domain: types hand, region and item (ingredient, container, tool, machine under it); one action
// per motion with its variables as typed parameters, its conditions as preconditions (place,
// holding and contents through one (place ?thing ?where) predicate; reaches through the derived
// (within ?thing ?region), which follows places up through containers and machines; each use and
// each value of a declared attribute a unary predicate: use-cut, status-whole), its effects as
// (conditional) effects, and the built-in rules the planner applies: a hand grasps only solids,
// two variables never bind one thing. Targets hold scene after scene, which a single goal cannot
// say, so the scenes are objects: (reach-scene ?done ?next) needs what the problem says scene ?next
// wants (wants-place, wants-contents with wants-inside, wants-<attribute>-<value>) and the goal is
// to have reached the last scene. A plan's reach-scene steps mark where each scene ends.
#pragma once

#include <string>

#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::task {

struct PddlTask {
  std::string domain, problem;  // two PDDL texts, each one (define ...)
};

// The domain of `world`'s library and the problem of its kitchen with `targets`. Throws
// Error(BadInput) with the targets file and JSON path for a target the kitchen cannot have.
PddlTask robot_pddl(const World& world, const Targets& targets);

}  // namespace foonkb::task
