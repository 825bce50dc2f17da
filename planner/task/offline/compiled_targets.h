// Compiled targets: each relevant scene's targets as checks on entity ids and value indices, and
// per targeted object its distances in the relaxation to this scene's targets and, in order, to
// those of every later scene (its chain).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "planner/task/offline/library_premises.h"
#include "planner/task/offline/relaxation.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::task::offline {

inline constexpr size_t kNoScene = static_cast<size_t>(-1);

struct Check {
  EntityId entity = 0;
  AttributeCode attribute = AttributeCode::Place;  // Place, Holding, Declared or Contents
  uint8_t declared = 0;
  EntityId value = 0;             // entity id or value index
  std::vector<EntityId> members;  // Contents: exactly these objects
  std::string text;               // "onion status cut"
  // Declared: the latest earlier scene (index into the compiled scenes) with a target on the same
  // thing's same attribute, and the value it wants there; kNoScene when none.
  size_t previous_scene = kNoScene;
  EntityId previous_value = 0;
};

struct CompiledScene {
  size_t index = 0;  // into Targets::scenes
  std::vector<Check> checks;
  std::vector<ObjectGoal> goals;  // distances to this scene's targets alone
  std::vector<ObjectGoal> chain;  // distances through this scene's and every later scene's targets, in order
};

// The checks of scene `s`'s targets, in file order. A target naming a thing the kitchen lacks, or an
// attribute a thing cannot have, throws Error(BadInput) with the targets file and JSON path.
std::vector<Check> scene_checks(const World& world, const Targets& targets, size_t s);

// The relevant scenes with targets, in order; builds the projections of the targeted objects. A
// target naming a thing the kitchen lacks, or an attribute a thing cannot have, throws
// Error(BadInput) with the targets file and JSON path.
std::vector<CompiledScene> compile_targets(const World& world, const Targets& targets, Relaxation& relaxation,
                                           const LibraryPremises& premises);

// The declared attributes the relaxation must track for these targets: those a target wants, and
// those a precondition of a needed motion (successors.h: needed_motions) reads. A lid no step and
// no target cares about stays out, so it does not multiply every object's graph.
std::vector<bool> projected_attributes(const World& world, const Targets& targets, const LibraryPremises& premises);

bool holds(const World& world, const WorldState& state, const Check& check);
bool all_hold(const World& world, const WorldState& state, const CompiledScene& scene);

}  // namespace foonkb::task::offline
