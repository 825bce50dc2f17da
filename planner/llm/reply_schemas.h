// The JSON Schemas of LLM replies, built into the program from data/schemas/llm_*.schema.json as
// llm::schemas::<file name without ".schema.json">, e.g. llm::schemas::llm_plan_reply. Each reply
// is checked against its schema (JsonSchema::embedded), and the same schema goes to the server as
// response_format.
#pragma once

#include <nlohmann/json.hpp>

#include "embedded/foonkb/llm/schemas.h"
#include "src/model/embedded_text.h"
#include "src/model/json_schema.h"

namespace foonkb::llm {

// The schema as sent in response_format and pasted into prompts: without "$schema" and "title",
// which OpenAI's strict structured outputs do not take.
nlohmann::json response_format_schema(const EmbeddedText& schema);

}  // namespace foonkb::llm
