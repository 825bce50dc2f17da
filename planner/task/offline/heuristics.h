// Heuristics: admissible lower bounds on the actions still needed for scenes [first, last), each
// measured on the relaxation's distances through those scenes' targets, and the max evaluator
// that combines them. Each bound depends on a premise about the motion library
// (library_premises.h); the evaluator leaves out a bound whose premise the library breaks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "planner/task/offline/relaxation.h"
#include "planner/task/world.h"

namespace foonkb::task::offline {

struct Problem;

inline constexpr unsigned kUnreachable = std::numeric_limits<unsigned>::max();

// One state, measured against the goals of scenes [first, last): what every bound reads.
struct Estimate {
  Estimate(const Problem& problem, const WorldState& state, size_t first, size_t last);

  const Problem& problem;
  const WorldState& state;
  size_t first, last;
  const std::vector<ObjectGoal>& goals;  // the chain through every later scene, or one scene's goals
  std::vector<size_t> nodes;              // per goal: the object's abstract node now
  bool dead_end = false;                  // some goal is unreachable from its node
  // Tool uses a wanted value needs (cut: a knife) that no hand holds.
  std::array<uint16_t, 8> missing_uses{};
  size_t missing = 0;
  // Picks no goal object's own way counts: containers that seal an object or must be poured out
  // of, and missing tools no goal object is.
  unsigned container_picks = 0;
  // The shared actions (Pour, Mix, Cook): one object's, or one pour per container that must be
  // poured out of plus the stirs.
  unsigned shared_actions = 0;
};

// One object's way and the picks it needs that its distance does not count.
unsigned single_object_bound(const Estimate& estimate);
// The exclusive actions of every object (none changes two objects, so they add up), the picks
// of things no goal object is, and the shared actions.
unsigned additive_bound(const Estimate& estimate);
// Premise one_thing_a_hand: what is picked up is put down again, but for what the hands empty now
// may hold at the end; so the puts are at least the picks less those hands.
unsigned hands_bound(const Estimate& estimate);
// The stirs scenes [first, last) need from the targets alone: where a target wants a stir value
// that the thing lacks at its previous target on that attribute (or now, for the first), a stir
// setting it happens in that window of scenes. One stir serves every window of its value it lies
// in, so per value the count is the most windows that do not overlap; the values add up.
unsigned stir_windows(const Problem& problem, const WorldState& state, size_t first, size_t last);
// Sum over objects of their distances through every scene from `scene` on: the tie-break that
// prefers, among equally short ways, end states closer to the later targets.
unsigned future_cost(const Problem& problem, const WorldState& state, size_t scene);

// The largest of the bounds whose premises the library keeps; kUnreachable for a dead end.
class MaxEvaluator {
 public:
  using Bound = unsigned (*)(const Estimate&);
  explicit MaxEvaluator(const LibraryPremises& premises);
  unsigned operator()(const Problem& problem, const WorldState& state, size_t first, size_t last) const;

 private:
  std::vector<Bound> bounds_;
};

}  // namespace foonkb::task::offline
