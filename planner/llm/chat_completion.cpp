#include "planner/llm/chat_completion.h"

namespace foonkb::llm {

using nlohmann::json;

std::optional<ChatReply> parse_chat_completion(const std::string& body) {
  json response = json::parse(body, nullptr, false);
  if (!response.is_object() || !response.contains("choices") || !response["choices"].is_array() ||
      response["choices"].empty() || !response["choices"][0].is_object())
    return std::nullopt;
  const json& choice = response["choices"][0];
  if (!choice.contains("message") || !choice["message"].is_object() || !choice["message"].contains("content") ||
      !choice["message"]["content"].is_string())
    return std::nullopt;
  ChatReply reply;
  reply.content = choice["message"]["content"].get<std::string>();
  // Servers send null (or leave it out) while they do not say why the reply ended.
  if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
    reply.finish_reason = choice["finish_reason"].get<std::string>();
  reply.response = std::move(response);
  return reply;
}

}  // namespace foonkb::llm
