// Successors: the actions that apply in a state, each motion's variables bound in an order planned
// once per motion, over the things relevant to the remaining scenes only.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/task/world.h"

namespace foonkb::task::offline {

struct Problem;

// Per entity: may a motion variable that is enumerated take it? Destination variables (an effect
// sets a place to them) also skip all but the non-dominated free regions.
struct Relevance {
  std::vector<bool> any, destination;
  std::vector<bool> motions;  // per motion of the world: needed
};

// Relevance for the scenes from `first` (index into Problem::scenes) on, in `state`: the targets'
// objects and places, what holds them, what is in a hand, the tools and containers whose use a
// needed motion demands, and the machines of motions that set a wanted value. A motion is needed
// when it moves things, sets a value a target wants, or sets a value a needed motion's precondition
// accepts; the others (a lid no step cares about) are never tried, and leaving them out of a plan
// keeps every other step valid.
Relevance relevant_things(const Problem& problem, const WorldState& state, size_t first);

// The motions (of those that apply in the kitchen, LibraryPremises::applies) that move things or
// set a value in `accepted` (per attribute * 256 + value: a value some target wants), closed under
// "sets a value that a needed motion's precondition accepts": a motion outside it sets only values
// nothing needed accepts, so no plan is longer without its steps.
std::vector<bool> needed_motions(const World& world, const std::vector<bool>& applies, std::vector<bool> accepted);

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const World& world);

  // Replaces `actions` with those that apply in `state`, in motion order, then by the binding
  // plan's tie-break order.
  void generate(const WorldState& state, const Relevance& relevance, std::vector<Action>& actions) const;

 private:
  // A variable is either taken from its domain or read off one bound before it (the place of an
  // object, what a hand holds); each condition is checked as soon as its variables are bound.
  struct BindStep {
    uint8_t variable = 0;
    uint8_t source = 0;
    enum How : uint8_t { Enumerate, PlaceOf, HeldBy } how = Enumerate;
    bool destination = false;      // an effect sets a place to this variable
    int8_t moved = -1;             // the variable whose place it sets, when that is one thing
    std::vector<EntityId> domain;  // Enumerate: the values in tie-break order
    std::vector<uint16_t> checks;
  };
  std::vector<BindStep> plan_binding(const CompiledMotion& motion) const;
  void bind(const WorldState& state, const Relevance& relevance, size_t motion, size_t depth, Action& action,
            std::vector<Action>& actions) const;

  const World* world_;
  std::vector<std::vector<BindStep>> binding_plans_;  // per motion
  std::vector<EntityId> home_region_;  // per entity: the region the kitchen file puts it on, or kNoEntity
};

}  // namespace foonkb::task::offline
