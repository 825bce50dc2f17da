#include "planner/llm/chat_client.h"

#include <curl/curl.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "planner/llm/chat_completion.h"
#include "src/model/error.h"

namespace foonkb::llm {

using nlohmann::json;

namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

// The body as it arrives, up to the cap: past it the transfer stops (curl reports a write error).
struct BoundedBody {
  std::string bytes;
  std::size_t cap = 0;
  bool over = false;
};

std::size_t append_bounded(char* data, std::size_t size, std::size_t count, void* target) {
  auto& body = *static_cast<BoundedBody*>(target);
  if (body.bytes.size() + size * count > body.cap) {
    body.over = true;
    return 0;
  }
  body.bytes.append(data, size * count);
  return size * count;
}

// What the server said went wrong: OpenAI's {"error":{"message":...}}, else the start of the body.
std::string error_detail(const std::string& body) {
  json parsed = json::parse(body, nullptr, false);
  if (parsed.is_object() && parsed.contains("error")) {
    const json& error = parsed["error"];
    if (error.is_object() && error.contains("message") && error["message"].is_string())
      return error["message"].get<std::string>();
    if (error.is_string()) return error.get<std::string>();
  }
  std::string detail = body.substr(0, 300);
  std::replace(detail.begin(), detail.end(), '\n', ' ');
  return detail;
}

// Servers may echo the key in an error ("Incorrect API key provided: sk-..."); it must not reach
// our messages.
std::string redact(std::string text, const std::string& key) {
  if (key.empty()) return text;
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at))
    text.replace(at, key.size(), "[api key]");
  return text;
}

}  // namespace

void ChatSettings::fill_from_environment() {
  if (base_url.empty()) base_url = environment("FOONKB_LLM_URL");
  if (model.empty()) model = environment("FOONKB_LLM_MODEL");
  if (api_key.empty()) api_key = environment("FOONKB_LLM_API_KEY");
}

json ChatSettings::describe() const {
  return {{"base_url", base_url},
          {"model", model},
          {"api_key", api_key.empty() ? "none" : "set (not recorded)"},
          {"temperature", temperature},
          {"seed", seed},
          {"max_tokens", max_tokens},
          {"connect_timeout_ms", connect_timeout.count()},
          {"total_timeout_ms", total_timeout.count()},
          {"max_retries", max_retries},
          {"max_reply_bytes", max_reply_bytes},
          {"max_echo_bytes", max_echo_bytes},
          {"initial_backoff_ms", initial_backoff.count()},
          {"backoff_factor", backoff_factor},
          {"max_backoff_ms", max_backoff.count()}};
}

ChatMessage ChatMessage::system(std::string text) { return {"system", {{ContentPart::Kind::Text, std::move(text)}}}; }
ChatMessage ChatMessage::user(std::string text) { return {"user", {{ContentPart::Kind::Text, std::move(text)}}}; }
std::string bounded_echo(const std::string& reply, std::size_t max_bytes) {
  if (reply.size() <= max_bytes) return reply;
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(reply[end]) & 0xC0) == 0x80) --end;  // a whole code point
  return reply.substr(0, end) + "\n[... " + std::to_string(reply.size() - end) + " more bytes of the reply cut]";
}

ChatMessage ChatMessage::assistant(std::string text) {
  return {"assistant", {{ContentPart::Kind::Text, std::move(text)}}};
}

ChatMessage& ChatMessage::add_image(std::string url) {
  parts.push_back({ContentPart::Kind::ImageUrl, std::move(url)});
  return *this;
}

std::string data_url(const std::string& mime_type, const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string encoded;
  encoded.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t chunk = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= static_cast<unsigned char>(bytes[i + 2]);
    encoded += kAlphabet[(chunk >> 18) & 63];
    encoded += kAlphabet[(chunk >> 12) & 63];
    encoded += i + 1 < bytes.size() ? kAlphabet[(chunk >> 6) & 63] : '=';
    encoded += i + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=';
  }
  return "data:" + mime_type + ";base64," + encoded;
}

// One easy handle for the client's life, so a keep-alive connection is reused between requests.
struct ChatClient::Connection {
  std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> handle{nullptr, &curl_easy_cleanup};
};

namespace {

struct Attempt {
  CURLcode code = CURLE_OK;
  std::string curl_message;
  long status = 0;
  std::string body;
  bool body_over_cap = false;
  std::chrono::milliseconds retry_after{0};
};

}  // namespace

ChatClient::ChatClient(ChatSettings settings) : settings_(std::move(settings)) {
  if (settings_.base_url.empty())
    throw Error(ErrorKind::Usage, "no LLM endpoint: pass --llm-url or set FOONKB_LLM_URL");
  if (settings_.model.empty()) throw Error(ErrorKind::Usage, "no LLM model: pass --model or set FOONKB_LLM_MODEL");
  while (!settings_.base_url.empty() && settings_.base_url.back() == '/') settings_.base_url.pop_back();
  static std::once_flag curl_initialised;
  std::call_once(curl_initialised, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  connection_ = std::make_unique<Connection>();
  connection_->handle.reset(curl_easy_init());
  if (!connection_->handle) throw Error(ErrorKind::Failed, "cannot create a libcurl handle");
}

ChatClient::~ChatClient() = default;
ChatClient::ChatClient(ChatClient&&) noexcept = default;
ChatClient& ChatClient::operator=(ChatClient&&) noexcept = default;

std::string ChatClient::endpoint() const { return settings_.base_url + "/chat/completions"; }

json ChatClient::request_body(const ChatRequest& request) const {
  json messages = json::array();
  for (const ChatMessage& message : request.messages) {
    json content;
    if (message.parts.size() == 1 && message.parts[0].kind == ContentPart::Kind::Text) {
      content = message.parts[0].value;
    } else {
      content = json::array();
      for (const ContentPart& part : message.parts) {
        if (part.kind == ContentPart::Kind::Text) content.push_back({{"type", "text"}, {"text", part.value}});
        else content.push_back({{"type", "image_url"}, {"image_url", {{"url", part.value}}}});
      }
    }
    messages.push_back({{"role", message.role}, {"content", std::move(content)}});
  }
  json body = {{"model", settings_.model},
               {"messages", std::move(messages)},
               {"temperature", settings_.temperature},
               {"seed", settings_.seed},
               {"stream", false}};
  if (settings_.max_tokens > 0) body["max_tokens"] = settings_.max_tokens;
  if (request.reply_format) {
    body["response_format"] = {{"type", "json_schema"},
                               {"json_schema",
                                {{"name", request.reply_format->name},
                                 {"schema", request.reply_format->schema},
                                 {"strict", request.reply_format->strict}}}};
  }
  return body;
}

ChatReply ChatClient::complete(const ChatRequest& request) {
  const std::string body = request_body(request).dump();
  const std::string url = endpoint();
  auto perform = [&] {
    Attempt attempt;
    CURL* curl = connection_->handle.get();
    curl_easy_reset(curl);
    // The header list holds the key only for the length of this call.
    std::unique_ptr<curl_slist, decltype(&curl_slist_free_all)> headers{nullptr, &curl_slist_free_all};
    auto add_header = [&](const std::string& line) {
      curl_slist* extended = curl_slist_append(headers.get(), line.c_str());
      if (!extended) throw Error(ErrorKind::Failed, "out of memory building HTTP headers");
      headers.release();
      headers.reset(extended);
    };
    add_header("Content-Type: application/json");
    add_header("Accept: application/json");
    add_header("Expect:");  // no 100-continue round trip for long prompts
    if (!settings_.api_key.empty()) add_header("Authorization: Bearer " + settings_.api_key);
    char curl_error[CURL_ERROR_SIZE] = "";
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers.get());
    curl_easy_setopt(curl, CURLOPT_POST, 1L);
    curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
    curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
    BoundedBody received{{}, settings_.max_reply_bytes, false};
    curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, &append_bounded);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &received);
    curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(settings_.connect_timeout.count()));
    curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(settings_.total_timeout.count()));
    curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);  // timeouts without SIGALRM, safe in threads
    curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, curl_error);
    // No Accept-Encoding: the body arrives as sent and counts against the cap as it is. A server
    // that compresses anyway sends bytes that are no JSON, refused below; nothing is inflated.
    attempt.code = curl_easy_perform(curl);
    // Servers may echo the key ("Incorrect API key provided: sk-..."): it is gone before anything
    // reads the body, so no reply, error or transcript holds it.
    attempt.body = redact(std::move(received.bytes), settings_.api_key);
    attempt.body_over_cap = received.over;
    attempt.curl_message = *curl_error ? curl_error : curl_easy_strerror(attempt.code);
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &attempt.status);
    curl_off_t retry_after = 0;
    if (curl_easy_getinfo(curl, CURLINFO_RETRY_AFTER, &retry_after) == CURLE_OK && retry_after > 0)
      attempt.retry_after = std::chrono::seconds(retry_after);
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, nullptr);
    return attempt;
  };

  const std::string where = "LLM endpoint " + url + ": ";
  std::chrono::milliseconds backoff = settings_.initial_backoff;
  const int attempts_allowed = 1 + std::max(0, settings_.max_retries);
  for (int attempt_number = 1;; ++attempt_number) {
    Attempt attempt = perform();
    const bool last = attempt_number >= attempts_allowed;
    const std::string tries = attempt_number == 1 ? "" : " after " + std::to_string(attempt_number) + " attempts";
    bool transient;
    std::string failure;
    if (attempt.body_over_cap) {
      throw Error(ErrorKind::Failed, where + "the reply is larger than the limit of " +
                                         std::to_string(settings_.max_reply_bytes) + " bytes (max_reply_bytes)" + tries);
    } else if (attempt.code == CURLE_OPERATION_TIMEDOUT) {
      throw Error(ErrorKind::Failed, where + "no answer within the timeout (connect " +
                                         std::to_string(settings_.connect_timeout.count()) + " ms, total " +
                                         std::to_string(settings_.total_timeout.count()) + " ms)" + tries);
    } else if (attempt.code != CURLE_OK) {
      transient = attempt.code == CURLE_COULDNT_CONNECT;
      failure = attempt.curl_message;
    } else if (attempt.status >= 200 && attempt.status < 300) {
      std::optional<ChatReply> reply = parse_chat_completion(attempt.body);
      if (!reply)
        throw Error(ErrorKind::Failed, where + "HTTP " + std::to_string(attempt.status) +
                                           " but not a chat completion (no choices[0].message.content): " +
                                           redact(error_detail(attempt.body), settings_.api_key));
      reply->attempts = attempt_number;
      return std::move(*reply);
    } else {
      transient = attempt.status == 429 || attempt.status >= 500;
      failure = "HTTP " + std::to_string(attempt.status) + ": " + error_detail(attempt.body);
    }
    if (!transient || last) throw Error(ErrorKind::Failed, where + redact(failure, settings_.api_key) + tries);
    std::this_thread::sleep_for(std::min(settings_.max_backoff, std::max(backoff, attempt.retry_after)));
    backoff = std::chrono::milliseconds(static_cast<std::int64_t>(backoff.count() * settings_.backoff_factor));
  }
}

}  // namespace foonkb::llm
