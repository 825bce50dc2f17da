#include "planner/llm/plan_reply.h"

#include <nlohmann/json.hpp>

#include "planner/llm/reply_schemas.h"
#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/json_schema.h"

namespace foonkb::llm {

using nlohmann::json;

namespace {

constexpr size_t kViolationsShown = 5;

}  // namespace

std::variant<std::vector<task::PlanStep>, std::string> parse_plan_reply(const std::string& content,
                                                                     const task::MotionLibrary& library) {
  json reply;
  try {
    // The one JSON reader (src/model/input_file.h): UTF-8, control characters, depth, numbers.
    reply = parse_json(content, "LLM reply");
  } catch (const Error& error) {
    return "the reply is not JSON (" + describe(error.where()) + error.message() + ")";
  }
  auto violations = JsonSchema::embedded(schemas::llm_plan_reply).validate(reply);
  if (!violations.empty()) {
    std::string text = "the reply does not follow the reply schema: ";
    for (size_t i = 0; i < violations.size() && i < kViolationsShown; ++i)
      text += (i ? "; " : "") + (violations[i].path.empty() ? "(document)" : violations[i].path) + ": " +
              violations[i].message;
    if (violations.size() > kViolationsShown)
      text += "; and " + std::to_string(violations.size() - kViolationsShown) + " more";
    return text;
  }
  std::vector<task::PlanStep> steps;
  for (const json& item : reply["steps"]) {
    task::PlanStep step;
    step.motion = item["motion"].get<std::string>();
    step.scene = item["scene"].get<int>();
    const task::Motion* motion = library.find_motion(step.motion);
    const json& arguments = item["arguments"];
    for (size_t i = 0; i < arguments.size(); ++i) {
      std::string name = motion && i < motion->variables.size() ? motion->variables[i].name.substr(1) : "";
      step.arguments.emplace_back(std::move(name), arguments[i].get<std::string>());
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace foonkb::llm
