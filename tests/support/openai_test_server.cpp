#include "tests/support/openai_test_server.h"

#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "src/model/error.h"

namespace foonkb::test {

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

std::string trim(const std::string& text) {
  auto begin = text.find_first_not_of(" \t");
  auto end = text.find_last_not_of(" \t\r");
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

void send_all(int connection, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    ssize_t written = ::send(connection, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (written <= 0) return;  // the client gave up (e.g. after its timeout)
    sent += static_cast<std::size_t>(written);
  }
}

std::string reason(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 401: return "Unauthorized";
    case 404: return "Not Found";
    case 429: return "Too Many Requests";
    case 500: return "Internal Server Error";
    case 502: return "Bad Gateway";
    case 503: return "Service Unavailable";
    default: return "Status";
  }
}

}  // namespace

OpenAiTestServer::Reply OpenAiTestServer::assistant(const std::string& content, const std::string& model) {
  nlohmann::json body = {
      {"id", "chatcmpl-test"},
      {"object", "chat.completion"},
      {"created", 0},
      {"model", model},
      {"choices",
       {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}, {"finish_reason", "stop"}}}},
      {"usage", {{"prompt_tokens", 0}, {"completion_tokens", 0}, {"total_tokens", 0}}}};
  return {200, body.dump(), {}, {}};
}

OpenAiTestServer::Reply OpenAiTestServer::error(int status, const std::string& message) {
  nlohmann::json body = {{"error", {{"message", message}, {"type", "test_error"}}}};
  return {status, body.dump(), {}, {}};
}

nlohmann::json OpenAiTestServer::Request::json() const { return nlohmann::json::parse(body, nullptr, false); }

OpenAiTestServer::OpenAiTestServer() {
  listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listener_ < 0) throw std::runtime_error("test server: socket() failed");
  int yes = 1;
  ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only
  address.sin_port = 0;                              // ephemeral
  if (::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener_, 16) != 0) {
    ::close(listener_);
    throw std::runtime_error("test server: cannot listen on 127.0.0.1");
  }
  socklen_t length = sizeof address;
  ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  thread_ = std::thread([this] { serve(); });
}

OpenAiTestServer::~OpenAiTestServer() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  stopping_.notify_all();
  thread_.join();
  ::close(listener_);
}

llm::ChatSettings OpenAiTestServer::client_settings() const {
  llm::ChatSettings settings;
  settings.base_url = base_url();
  settings.model = "test-model";
  settings.initial_backoff = std::chrono::milliseconds(20);
  settings.max_backoff = std::chrono::milliseconds(200);
  settings.connect_timeout = std::chrono::milliseconds(2000);
  settings.total_timeout = std::chrono::milliseconds(5000);
  return settings;
}

std::string OpenAiTestServer::base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

void OpenAiTestServer::enqueue(Reply reply) {
  std::lock_guard lock(mutex_);
  script_.push_back(std::move(reply));
}

std::vector<OpenAiTestServer::Request> OpenAiTestServer::requests() const {
  std::lock_guard lock(mutex_);
  return requests_;
}

std::size_t OpenAiTestServer::pending() const {
  std::lock_guard lock(mutex_);
  return script_.size();
}

void OpenAiTestServer::serve() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stop_) return;
    }
    pollfd waiting{listener_, POLLIN, 0};
    if (::poll(&waiting, 1, 50) <= 0) continue;
    int connection = ::accept(listener_, nullptr, nullptr);
    if (connection < 0) continue;
    timeval receive_timeout{5, 0};  // a client that sends half a request cannot hang the server
    ::setsockopt(connection, SOL_SOCKET, SO_RCVTIMEO, &receive_timeout, sizeof receive_timeout);
    answer(connection);
    ::close(connection);
  }
}

void OpenAiTestServer::answer(int connection) {
  std::string data;
  char buffer[8192];
  auto receive = [&] {
    ssize_t count = ::recv(connection, buffer, sizeof buffer, 0);
    if (count <= 0) return false;
    data.append(buffer, static_cast<std::size_t>(count));
    return true;
  };
  std::size_t header_end;
  while ((header_end = data.find("\r\n\r\n")) == std::string::npos)
    if (!receive()) return;

  Request request;
  std::size_t line_end = data.find("\r\n");
  std::string request_line = data.substr(0, line_end);
  std::size_t first_space = request_line.find(' ');
  std::size_t second_space = request_line.find(' ', first_space + 1);
  request.method = request_line.substr(0, first_space);
  request.path = request_line.substr(first_space + 1, second_space - first_space - 1);
  for (std::size_t at = line_end + 2; at < header_end;) {
    std::size_t next = data.find("\r\n", at);
    std::string line = data.substr(at, next - at);
    if (auto colon = line.find(':'); colon != std::string::npos)
      request.headers[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 1));
    at = next + 2;
  }
  std::size_t body_length = 0;
  if (auto length = request.headers.find("content-length"); length != request.headers.end())
    body_length = std::stoul(length->second);
  if (auto expect = request.headers.find("expect"); expect != request.headers.end() &&
                                                     lower(expect->second) == "100-continue")
    send_all(connection, "HTTP/1.1 100 Continue\r\n\r\n");
  while (data.size() < header_end + 4 + body_length)
    if (!receive()) return;
  request.body = data.substr(header_end + 4, body_length);

  Reply reply;
  {
    std::unique_lock lock(mutex_);
    requests_.push_back(request);
    if (request.method != "POST" || request.path != "/v1/chat/completions") {
      reply = error(404, "no route for " + request.method + " " + request.path);
    } else if (script_.empty()) {
      reply = error(500, "the test server has no scripted reply left");
    } else {
      reply = std::move(script_.front());
      script_.pop_front();
    }
    if (reply.delay.count() > 0 && stopping_.wait_for(lock, reply.delay, [this] { return stop_; })) return;
  }
  std::string response = "HTTP/1.1 " + std::to_string(reply.status) + " " + reason(reply.status) + "\r\n";
  response += "Content-Type: application/json\r\nConnection: close\r\n";
  for (const auto& [name, value] : reply.headers) response += name + ": " + value + "\r\n";
  response += "Content-Length: " + std::to_string(reply.body.size()) + "\r\n\r\n" + reply.body;
  send_all(connection, response);
}

llm::ChatRequest hello() {
  llm::ChatRequest request;
  request.messages = {llm::ChatMessage::system("You are a test."), llm::ChatMessage::user("Say hi.")};
  return request;
}

std::string failure_of(llm::ChatClient& client, const llm::ChatRequest& request) {
  try {
    client.complete(request);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::Failed);
    return error.what();
  }
  FAIL("the request did not fail");
  return "";
}

}  // namespace foonkb::test
