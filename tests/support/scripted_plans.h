// Plans in the LLM planner's reply format, for scripted servers: a correct plan of a project
// recipe in the dual UR3e kitchen, and the reply that proposes a range of its steps.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace foonkb::test {

struct ScriptedStep {
  std::string motion;
  std::vector<std::string> arguments;  // in the motion's variable order
};
using ScriptedPlan = std::vector<ScriptedStep>;

// data/recipes/beef_stir_fry in data/environments/dual_ur3e.json: pan on the stove, beef in,
// cook, serve. The pan and the plate are in the Right storage, which only the right arm reaches.
ScriptedPlan beef_stir_fry_plan();

// The reply {"thoughts", "steps"} with the plan's steps [from, to), every step in scene 1 (the
// planner assigns the scenes itself).
std::string plan_reply(const ScriptedPlan& plan, size_t from = 0, size_t to = std::numeric_limits<size_t>::max());

}  // namespace foonkb::test
