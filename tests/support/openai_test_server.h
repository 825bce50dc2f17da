// OpenAiTestServer: a small real HTTP/1.1 server for tests, bound to 127.0.0.1 on an ephemeral
// port, answering `POST /v1/chat/completions` from a script: a queue of replies (status, body or
// assistant content, extra headers, an optional delay to simulate a stalled model). It records
// every request (path, headers, body) for assertions. One connection at a time, "Connection:
// close"; an exhausted script answers 500 so a test that asks too often fails loudly.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "planner/llm/chat_client.h"

namespace foonkb::test {

class OpenAiTestServer {
 public:
  struct Reply {
    int status = 200;
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
    std::chrono::milliseconds delay{0};  // wait before answering
  };
  // A chat.completion whose assistant message is `content`.
  static Reply assistant(const std::string& content, const std::string& model = "test-model");
  // An OpenAI-style error body {"error":{"message":...}} with `status`.
  static Reply error(int status, const std::string& message);

  struct Request {
    std::string method, path;
    std::map<std::string, std::string> headers;  // names lower-cased
    std::string body;
    nlohmann::json json() const;  // the body parsed (discarded value when it is not JSON)
  };

  OpenAiTestServer();  // listening when constructed
  ~OpenAiTestServer();
  OpenAiTestServer(const OpenAiTestServer&) = delete;
  OpenAiTestServer& operator=(const OpenAiTestServer&) = delete;

  int port() const { return port_; }
  std::string base_url() const;  // "http://127.0.0.1:<port>/v1"
  // Settings for a client of this server: model "test-model", retries after 20 ms doubling up to
  // 200 ms, 2 s to connect and 5 s an attempt, so that a test that goes wrong fails quickly.
  llm::ChatSettings client_settings() const;

  void enqueue(Reply reply);
  std::vector<Request> requests() const;
  std::size_t pending() const;  // scripted replies not yet used

 private:
  void serve();
  void answer(int connection);

  int listener_ = -1;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable stopping_;
  bool stop_ = false;
  std::deque<Reply> script_;
  std::vector<Request> requests_;
  std::thread thread_;
};

// A short chat request: a system and a user message.
llm::ChatRequest hello();

// The message of the Failed error `request` ends in (the test fails when it does not fail).
std::string failure_of(llm::ChatClient& client, const llm::ChatRequest& request);

}  // namespace foonkb::test
