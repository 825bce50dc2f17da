// The LLM's plan reply: its text read as JSON (the one JSON reader, so UTF-8, control characters,
// depth and numbers are checked as in every file), checked against the reply schema
// (data/schemas/llm_plan_reply.schema.json) and turned into plan steps. A reply that cannot be used
// is no error of the program but a failed round: what is wrong comes back as text, the feedback the
// next round sends.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "planner/task/motion_library.h"
#include "planner/task/plan.h"

namespace foonkb::llm {

// The reply's steps as plan steps (arguments named by the motion's variable order), or what is
// wrong with the reply (at most a few schema violations, and how many more there are).
std::variant<std::vector<task::PlanStep>, std::string> parse_plan_reply(const std::string& content,
                                                                     const task::MotionLibrary& library);

}  // namespace foonkb::llm
