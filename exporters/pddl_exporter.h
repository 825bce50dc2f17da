// FOON as PDDL, in the layout of the FOON-to-PDDL work (Paulius et al., foon_to_pddl): each unit an
// action without parameters named after its motion and position (pour_3), the recipe's objects
// constants, its states facts: a state with a related object or ingredients is a binary predicate
// (in water cup: "water in [cup]", contains bowl salt: "bowl contains {salt}"), any other state a
// unary one (is-chopped onion). An action needs its input nodes' facts, adds its output nodes' and
// deletes the input facts its outputs drop. The problem starts from the input nodes no unit makes
// and wants the goal: the last unit's outputs that no unit takes in (all of them when each is
// taken in). Plain STRIPS with types, so every PDDL planner reads it (docs/formats.md, "PDDL").
#pragma once

#include <string>

#include "src/model/foon.h"

namespace foonkb {

struct FoonPddl {
  std::string domain, problem;  // two PDDL texts, each one (define ...)
};

// `name` names the domain and the problem (a recipe's name, "universe", a tree file's stem).
FoonPddl foon_pddl(const Recipe& recipe, const std::string& name);

}  // namespace foonkb
