// OfflinePlanner: the default task planner; deterministic, no network. It searches over the motion
// library from the start state through the targets of every relevant scene in order (a scene counts
// as reached as soon as its targets hold), filling in the steps a video omits (cutting the onion).
// Every search is A* with an admissible heuristic; docs/planner.md describes the relaxation, the
// bounds, the modes and what a proof of "shortest" covers. The parts live in planner/task/offline/.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "planner/task/plan.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::task {

struct PlannerSettings {
  size_t max_expansions = 1'000'000;  // states taken from the open lists of one plan() call, in all
  size_t max_depth = 250;             // actions in a plan
  enum class Mode { Shortest, Lookahead, Joint, Greedy } mode = Mode::Shortest;
  size_t max_backtracks = 16;         // Lookahead, Shortest: other end states tried per scene
  size_t proof_expansions = 1'000;    // Shortest: states for proving the Lookahead plan shortest, at most
  size_t suffix_expansions = 2'000;   // Shortest: states for shortening the Lookahead plan's rests, in all
  size_t improve_expansions = 500;    // Shortest: states for shortening a plan the proof left unproven, in all
  unsigned improve_weight = 2;        // Shortest: those searches take the least g + improve_weight * h first
};

enum class PlanStatus {
  ProvenShortest,  // a plan, and no plan has fewer steps (Shortest, Joint)
  Solved,          // a plan, not proven shortest
  NoPlan,          // no plan exists
  LimitReached,    // no plan found before a setting ran out, so "no plan" is not proven
};

struct PlanResult {
  PlanStatus status = PlanStatus::NoPlan;
  Plan plan;                    // steps carry their 1-based targets scene
  std::vector<Action> actions;  // the same steps, resolved
  size_t expansions = 0, generated = 0;
  size_t fewest_possible = 0;   // no plan has fewer steps than this (Shortest, Joint; 0 = not known)
  int failed_scene = 0;         // 1-based targets scene that could not be reached, 0 when solved
  std::string reason;           // why not, in words

  bool solved() const { return status == PlanStatus::ProvenShortest || status == PlanStatus::Solved; }
};

class OfflinePlanner {
 public:
  // Compiles the targets against the world, both of which must outlive the planner; a target
  // naming a thing the kitchen lacks, or an attribute a thing cannot have, throws Error(BadInput)
  // with the targets file and JSON path.
  OfflinePlanner(const World& world, const Targets& targets, PlannerSettings settings = {});

  // From the world's initial state, or from `start` with the scenes before `first_scene`
  // (0-based index into Targets::scenes) taken as done: re-planning after a failed step.
  PlanResult plan() const;
  PlanResult plan(const WorldState& start, size_t first_scene) const;

  // Do the targets of scene `scene` (0-based) hold in `state`? Irrelevant scenes always hold.
  bool satisfied(const WorldState& state, size_t scene) const;
  // The targets of `scene` that `state` misses, in words ("onion: status must be cut, is whole").
  std::vector<std::string> unmet(const WorldState& state, size_t scene) const;

  const PlannerSettings& settings() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;  // shared by copies: it is immutable
};

}  // namespace foonkb::task
