// The reply an OpenAI-compatible server's response body holds: choices[0].message.content, a
// string, and its finish_reason. Whatever else the body holds (or whether it is JSON at all) decides
// only whether there is a reply; the client refuses a body without one, naming the endpoint.
#pragma once

#include <optional>
#include <string>

#include "planner/llm/chat_client.h"

namespace foonkb::llm {

// The reply, attempts left 0; nullopt when the body is no chat completion.
std::optional<ChatReply> parse_chat_completion(const std::string& body);

}  // namespace foonkb::llm
