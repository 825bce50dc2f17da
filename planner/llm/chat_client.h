// ChatClient: one OpenAI-compatible chat completion, `POST {base_url}/chat/completions`, over
// libcurl. Works with OpenAI, Ollama's /v1 and llama.cpp's llama-server. A request is system and
// user messages (user content may mix text and images as data URLs) and, optionally, a JSON Schema
// the reply must follow (`response_format` of type json_schema, strict). 429 and 5xx answers and
// refused connections are retried a bounded number of times with exponential backoff; a timeout is
// not retried (a stalled model would only stall again). A reply body is capped in size and taken
// as sent (no compression is asked for, none is inflated). The API key goes into the Authorization
// header and nowhere else: not into errors, request bodies, descriptions or transcripts; where a
// server echoes it, the reply holds "[api key]" instead.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace foonkb::llm {

struct ChatSettings {
  std::string base_url;  // ".../v1"; "/chat/completions" is appended
  std::string model;
  std::string api_key;   // optional; sent as "Authorization: Bearer <key>" only
  double temperature = 0.0;
  std::int64_t seed = 0;  // sent with every request, so runs repeat where the server honours it
  int max_tokens = 0;     // 0: the server's default
  std::chrono::milliseconds connect_timeout{10'000};
  std::chrono::milliseconds total_timeout{300'000};  // a whole attempt, generation included
  int max_retries = 3;                               // further attempts after 429, 5xx, refused
  std::chrono::milliseconds initial_backoff{1'000};  // wait before the first retry
  double backoff_factor = 2.0;
  std::chrono::milliseconds max_backoff{30'000};  // also caps a server's Retry-After
  // A reply body past this many bytes is refused as it arrives (a runaway or hostile server).
  std::size_t max_reply_bytes = 4u << 20;
  // What of a reply goes back to the model in the next round (bounded_echo).
  std::size_t max_echo_bytes = 64u << 10;

  // Fills base_url, model and api_key from FOONKB_LLM_URL, FOONKB_LLM_MODEL and FOONKB_LLM_API_KEY
  // where they are empty.
  void fill_from_environment();
  // Everything but the key, for reports and transcripts.
  nlohmann::json describe() const;
};

// One part of a message's content: text, or an image given by URL (usually a data URL).
struct ContentPart {
  enum class Kind { Text, ImageUrl };
  Kind kind = Kind::Text;
  std::string value;  // the text, or the URL
};

struct ChatMessage {
  std::string role;  // "system", "user" or "assistant"
  std::vector<ContentPart> parts;

  static ChatMessage system(std::string text);
  static ChatMessage user(std::string text);
  static ChatMessage assistant(std::string text);
  ChatMessage& add_image(std::string url);
};

// `reply` as the assistant message of the next round: its first `max_bytes` (whole code points) and
// a note of how much was cut, so that a huge malformed reply does not grow every later request.
std::string bounded_echo(const std::string& reply, std::size_t max_bytes);

// "data:<mime>;base64,<bytes in base64>", for an image part.
std::string data_url(const std::string& mime_type, const std::string& bytes);

// The reply must be JSON that follows `schema` (response_format json_schema).
struct ReplyFormat {
  std::string name;  // [a-zA-Z0-9_-], e.g. "plan_reply"
  nlohmann::json schema;
  bool strict = true;
};

struct ChatRequest {
  std::vector<ChatMessage> messages;
  std::optional<ReplyFormat> reply_format;
};

struct ChatReply {
  std::string content;        // the assistant message's text
  std::string finish_reason;  // "stop", "length", ... ("" when the server gives none)
  nlohmann::json response;    // the whole response body
  int attempts = 0;           // HTTP attempts it took
};

class ChatClient {
 public:
  // Throws Error(Usage) when base_url or model is empty.
  explicit ChatClient(ChatSettings settings);
  ~ChatClient();
  ChatClient(ChatClient&&) noexcept;
  ChatClient& operator=(ChatClient&&) noexcept;

  const ChatSettings& settings() const { return settings_; }
  // The endpoint, base_url + "/chat/completions".
  std::string endpoint() const;
  // The JSON body the request is sent as (no key in it), also what transcripts store.
  nlohmann::json request_body(const ChatRequest& request) const;

  // Sends the request, retrying as the settings say. Error(Failed) for a timeout, a network error,
  // an HTTP error after the retries, or a body that is not an OpenAI chat completion; the message
  // names the endpoint and the HTTP status, never the key.
  ChatReply complete(const ChatRequest& request);

 private:
  struct Connection;  // the CURL easy handle, reused across requests
  ChatSettings settings_;
  std::unique_ptr<Connection> connection_;
};

}  // namespace foonkb::llm
