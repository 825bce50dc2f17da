// Prompt files: the words of an LLM prompt kept as data (data/prompts/<name>, or
// $FOONKB_DATA_DIR/prompts/<name>) after the paper's parts. "system" holds the background, the
// role, the task, a thought process (a list), constraints (a list) and the output format; "user"
// the headings of the user message; "few_shot" the worked examples. Every part a prompt uses is checked when the file is read,
// so a broken file throws Error(BadInput) naming the part.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace foonkb::llm {

// The parts a prompt needs beyond the system message's own.
struct PromptParts {
  std::vector<std::string> user;  // texts under "user"
  // The few-shot examples under "few_shot": each an object with these texts and a "reply" object.
  std::vector<std::string> example_texts;
};

// The file read and checked; `what` names it in errors ("LLM planner prompt file").
nlohmann::json load_prompt_file(std::string_view name, std::string_view what, const PromptParts& parts);

// The system message: background, role, task, "Think step by step:" with the numbered thought
// process, the constraints as a list, the output format.
std::string system_message(const nlohmann::json& system);

// `text` with every "{slot}" replaced by `value`.
std::string filled(const std::string& text, std::string_view slot, std::string_view value);

}  // namespace foonkb::llm
