#include <catch2/catch.hpp>

#include <cstdlib>

#include "planner/llm/chat_client.h"
#include "src/model/error.h"
#include "tests/support/openai_test_server.h"

using namespace foonkb;
using namespace foonkb::llm;
using foonkb::test::OpenAiTestServer;
using foonkb::test::failure_of;
using foonkb::test::hello;
using nlohmann::json;

namespace {



}  // namespace

TEST_CASE("a chat completion sends model, messages, schema and key, and returns the content") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(R"({"answer": 42})"));
  ChatSettings settings = server.client_settings();
  settings.api_key = "sk-test-secret";
  settings.seed = 7;
  ChatClient client(settings);
  ChatRequest request = hello();
  request.reply_format = ReplyFormat{"answer", json::parse(R"({"type":"object"})"), true};
  ChatReply reply = client.complete(request);
  CHECK(reply.content == R"({"answer": 42})");
  CHECK(reply.finish_reason == "stop");
  CHECK(reply.attempts == 1);

  auto requests = server.requests();
  REQUIRE(requests.size() == 1);
  CHECK(requests[0].path == "/v1/chat/completions");
  CHECK(requests[0].headers.at("authorization") == "Bearer sk-test-secret");
  CHECK(requests[0].headers.at("content-type") == "application/json");
  json body = requests[0].json();
  CHECK(body["model"] == "test-model");
  CHECK(body["seed"] == 7);
  CHECK(body["temperature"] == 0.0);
  CHECK(body["messages"][0] == json({{"role", "system"}, {"content", "You are a test."}}));
  CHECK(body["messages"][1]["role"] == "user");
  CHECK(body["response_format"]["type"] == "json_schema");
  CHECK(body["response_format"]["json_schema"]["name"] == "answer");
  CHECK(body["response_format"]["json_schema"]["strict"] == true);
  CHECK(body["response_format"]["json_schema"]["schema"] == json({{"type", "object"}}));
  CHECK(body.dump().find("sk-test-secret") == std::string::npos);
  CHECK(client.settings().describe().dump().find("sk-test-secret") == std::string::npos);
}

TEST_CASE("user content with an image is sent as text and image_url parts") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant("ok"));
  ChatClient client(server.client_settings());
  ChatRequest request;
  request.messages = {ChatMessage::user("What is cooking?")};
  request.messages[0].add_image(data_url("image/jpeg", "\xff\xd8\xff"));
  client.complete(request);
  json content = server.requests().at(0).json()["messages"][0]["content"];
  REQUIRE(content.is_array());
  CHECK(content[0] == json({{"type", "text"}, {"text", "What is cooking?"}}));
  CHECK(content[1]["type"] == "image_url");
  CHECK(content[1]["image_url"]["url"] == "data:image/jpeg;base64,/9j/");
  CHECK(data_url("text/plain", "ab") == "data:text/plain;base64,YWI=");
  CHECK(data_url("text/plain", "abcd") == "data:text/plain;base64,YWJjZA==");
}

TEST_CASE("HTTP 500 is retried and then succeeds") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::error(500, "model is loading"));
  server.enqueue(OpenAiTestServer::error(503, "still loading"));
  server.enqueue(OpenAiTestServer::assistant("done"));
  ChatClient client(server.client_settings());
  ChatReply reply = client.complete(hello());
  CHECK(reply.content == "done");
  CHECK(reply.attempts == 3);
  CHECK(server.requests().size() == 3);
}

TEST_CASE("429 backs off, honouring Retry-After up to the cap, and gives up after the retries") {
  OpenAiTestServer server;
  auto limited = OpenAiTestServer::error(429, "rate limited");
  limited.headers = {{"Retry-After", "1"}};
  server.enqueue(limited);
  server.enqueue(OpenAiTestServer::assistant("after the wait"));
  ChatSettings settings = server.client_settings();
  settings.max_backoff = std::chrono::milliseconds(300);
  ChatClient client(settings);
  auto started = std::chrono::steady_clock::now();
  CHECK(client.complete(hello()).content == "after the wait");
  // Retry-After said 1 s, the cap says 300 ms: the client waited at least the capped time.
  CHECK(std::chrono::steady_clock::now() - started >= std::chrono::milliseconds(300));

  for (int i = 0; i < 4; ++i) server.enqueue(OpenAiTestServer::error(429, "rate limited"));
  std::string message = failure_of(client, hello());
  CHECK(message.find("HTTP 429: rate limited after 4 attempts") != std::string::npos);
  CHECK(message.find(server.base_url() + "/chat/completions") != std::string::npos);
  CHECK(server.pending() == 0);
}

TEST_CASE("a client error is not retried") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::error(400, "response_format is not supported"));
  ChatClient client(server.client_settings());
  CHECK(failure_of(client, hello()).find("HTTP 400: response_format is not supported") != std::string::npos);
  CHECK(server.requests().size() == 1);
}

TEST_CASE("a stalled server ends in a timeout error, without retries") {
  OpenAiTestServer server;
  auto stalled = OpenAiTestServer::assistant("too late");
  stalled.delay = std::chrono::milliseconds(10'000);
  server.enqueue(stalled);
  ChatSettings settings = server.client_settings();
  settings.total_timeout = std::chrono::milliseconds(300);
  ChatClient client(settings);
  std::string message = failure_of(client, hello());
  CHECK(message.find("no answer within the timeout") != std::string::npos);
  CHECK(message.find("total 300 ms") != std::string::npos);
  CHECK(server.requests().size() == 1);
}

TEST_CASE("a refused connection is retried, then reported") {
  int port;
  {
    OpenAiTestServer closed;  // a port that was just free, now with nobody listening
    port = closed.port();
  }
  ChatSettings settings;
  settings.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1/";
  settings.model = "m";
  settings.max_retries = 1;
  settings.initial_backoff = std::chrono::milliseconds(10);
  ChatClient client(settings);
  CHECK(client.endpoint() == "http://127.0.0.1:" + std::to_string(port) + "/v1/chat/completions");
  CHECK(failure_of(client, hello()).find("after 2 attempts") != std::string::npos);
}

TEST_CASE("a key echoed by the server never reaches the error message") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::error(401, "Incorrect API key provided: sk-echoed-key"));
  ChatSettings settings = server.client_settings();
  settings.api_key = "sk-echoed-key";
  ChatClient client(settings);
  std::string message = failure_of(client, hello());
  CHECK(message.find("sk-echoed-key") == std::string::npos);
  CHECK(message.find("Incorrect API key provided: [api key]") != std::string::npos);
}

TEST_CASE("a 200 answer that is not a chat completion is an error") {
  OpenAiTestServer server;
  server.enqueue({200, R"({"object": "list", "data": []})", {}, {}});
  ChatClient client(server.client_settings());
  CHECK(failure_of(client, hello()).find("not a chat completion") != std::string::npos);
}

TEST_CASE("settings come from the environment where not given, and are required") {
  ::setenv("FOONKB_LLM_URL", "http://127.0.0.1:9/v1", 1);
  ::setenv("FOONKB_LLM_MODEL", "from-environment", 1);
  ::setenv("FOONKB_LLM_API_KEY", "sk-from-environment", 1);
  ChatSettings settings;
  settings.model = "from-flag";
  settings.fill_from_environment();
  CHECK(settings.base_url == "http://127.0.0.1:9/v1");
  CHECK(settings.model == "from-flag");
  CHECK(settings.api_key == "sk-from-environment");
  CHECK(settings.describe().dump().find("sk-from-environment") == std::string::npos);
  ::unsetenv("FOONKB_LLM_URL");
  ::unsetenv("FOONKB_LLM_MODEL");
  ::unsetenv("FOONKB_LLM_API_KEY");
  try {
    ChatClient client{ChatSettings{}};
    FAIL("no error for missing settings");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::Usage);
    CHECK(std::string(error.what()).find("FOONKB_LLM_URL") != std::string::npos);
  }
}
