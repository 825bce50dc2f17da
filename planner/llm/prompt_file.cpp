#include "planner/llm/prompt_file.h"

#include "planner/task/json_input.h"
#include "src/model/input_file.h"

namespace foonkb::llm {

using nlohmann::json;

namespace {

std::string numbered(const json& lines) {
  std::string text;
  for (size_t i = 0; i < lines.size(); ++i) text += std::to_string(i + 1) + ". " + lines[i].get<std::string>() + "\n";
  return text;
}

std::string bulleted(const json& lines) {
  std::string text;
  for (const json& line : lines) text += "- " + line.get<std::string>() + "\n";
  return text;
}

}  // namespace

json load_prompt_file(std::string_view name, std::string_view what, const PromptParts& parts) {
  const std::filesystem::path path = task::default_data_file("prompts/" + std::string(name));
  const std::string file = path.string();
  json data = read_json_file(path, std::string(what));
  auto require = [&](const json& parent, const std::string& base, const std::string& key, bool list) {
    const std::string where = task::json_path(base, key);
    if (!parent.is_object() || !parent.contains(key)) task::fail(file, where, "missing");
    const json& value = parent[key];
    if (list ? !value.is_array() : !value.is_string()) task::fail(file, where, list ? "must be a list" : "must be text");
    if (list)
      for (size_t i = 0; i < value.size(); ++i)
        if (!value[i].is_string()) task::fail(file, task::json_path(where, i), "must be text");
  };
  if (!data.is_object() || !data.contains("system") || !data.contains("user"))
    task::fail(file, "", "needs \"system\" and \"user\"");
  for (const char* key : {"background", "role", "task", "output_format"}) require(data["system"], "/system", key, false);
  for (const char* key : {"thought_process", "constraints"}) require(data["system"], "/system", key, true);
  for (const std::string& key : parts.user) require(data["user"], "/user", key, false);
  if (!data.contains("few_shot") || !data["few_shot"].is_array()) task::fail(file, "/few_shot", "must be a list");
  for (size_t i = 0; i < data["few_shot"].size(); ++i) {
    const json& example = data["few_shot"][i];
    const std::string base = task::json_path("/few_shot", i);
    for (const std::string& key : parts.example_texts) require(example, base, key, false);
    if (!example.contains("reply") || !example["reply"].is_object()) task::fail(file, base + "/reply", "must be an object");
  }
  return data;
}

std::string system_message(const json& system) {
  return system["background"].get<std::string>() + "\n\n" + system["role"].get<std::string>() + "\n\n" +
         system["task"].get<std::string>() + "\n\nThink step by step:\n" + numbered(system["thought_process"]) +
         "\nConstraints:\n" + bulleted(system["constraints"]) + "\n" + system["output_format"].get<std::string>();
}

std::string filled(const std::string& text, std::string_view slot, std::string_view value) {
  std::string marker(1, '{');
  marker.append(slot);
  marker.push_back('}');
  std::string result;
  size_t from = 0;
  for (size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, from)) {
    result.append(text, from, at - from);
    result.append(value);
    from = at + marker.size();
  }
  result.append(text, from, std::string::npos);
  return result;
}

}  // namespace foonkb::llm
