#include "planner/llm/reply_schemas.h"

namespace foonkb::llm {

nlohmann::json response_format_schema(const EmbeddedText& schema) {
  nlohmann::json document = JsonSchema::embedded(schema).document();
  document.erase("$schema");
  document.erase("title");
  return document;
}

}  // namespace foonkb::llm
