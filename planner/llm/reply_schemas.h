// The JSON Schemas of LLM replies, built into the program from data/schemas/llm_*.schema.json.
// A name is the file name without ".schema.json", e.g. "llm_plan_reply". Each reply is checked
// against its schema here, and the same schema goes to the server as response_format.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "src/model/json_schema.h"

namespace foonkb::llm {

// Compiled once; Error(Failed) for a name that is not built in.
const JsonSchema& reply_schema(std::string_view name);
// The schema as sent in response_format and pasted into prompts: without "$schema" and "title",
// which OpenAI's strict structured outputs do not take.
nlohmann::json response_format_schema(std::string_view name);

}  // namespace foonkb::llm
