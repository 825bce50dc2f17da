#include "planner/llm/reply_schemas.h"

#include <map>
#include <string>

#include "src/model/error.h"

namespace foonkb::llm {
namespace schemas {
const std::map<std::string, std::string_view, std::less<>>& embedded_texts();
}

const JsonSchema& reply_schema(std::string_view name) {
  // Filled on first use and never changed after.
  static const std::map<std::string, JsonSchema, std::less<>> compiled = [] {
    std::map<std::string, JsonSchema, std::less<>> result;
    for (const auto& [schema_name, text] : schemas::embedded_texts())
      result.emplace(schema_name,
                     JsonSchema(nlohmann::json::parse(text), "data/schemas/" + schema_name + ".schema.json"));
    return result;
  }();
  auto found = compiled.find(name);
  if (found == compiled.end()) throw Error(ErrorKind::Failed, "no built-in reply schema named " + std::string(name));
  return found->second;
}

nlohmann::json response_format_schema(std::string_view name) {
  nlohmann::json schema = reply_schema(name).document();
  schema.erase("$schema");
  schema.erase("title");
  return schema;
}

}  // namespace foonkb::llm
