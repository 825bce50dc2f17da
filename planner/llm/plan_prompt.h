// The prompts of the LLM planner, after the paper: a system message (background on FOON, role-play,
// the task, a step-by-step thought process, constraints, the output format) and a user message (the
// allowed actions from the motion library, the object attributes from the environment, the
// subtitles and targets per scene, few-shot examples, and the reply schema pasted in). The words
// and the examples are data (data/prompts/plan.json, or $FOONKB_DATA_DIR/prompts/plan.json); a
// broken file throws Error(BadInput) naming the part. The pieces are separate functions so that other
// prompts (target estimation from video) reuse the background and the kitchen description.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::llm {

// What FOON is and how the robot's motions are functional units with variables.
std::string foon_background();
// Every motion of the library: its variables in argument order with their kinds, its
// preconditions and its effects, in words.
std::string describe_motions(const task::MotionLibrary& library);
// Every hand, region and object of the kitchen in `state`: type, place, contents, declared attributes.
std::string describe_kitchen(const task::World& world, const task::WorldState& state);
// The scenes with their target object states; irrelevant scenes are listed as such.
std::string describe_targets(const task::Targets& targets);

struct PlanPrompt {
  std::string system;
  std::string user;
};

// The first request of a planning conversation: the whole recipe from the world's initial state.
PlanPrompt plan_prompt(const task::World& world, const task::Targets& targets, const nlohmann::json& reply_schema);
// The first request of a conversation about one scene (0-based) alone, from `state`, where the
// scenes before it left the kitchen: the paper's per-scene mode.
PlanPrompt scene_prompt(const task::World& world, const task::WorldState& state, const task::Targets& targets,
                        size_t scene, const nlohmann::json& reply_schema);

}  // namespace foonkb::llm
