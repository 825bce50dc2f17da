// A misbehaving OpenAI-compatible server (issue 14): a reply past the size cap is refused as it
// arrives; no compression is asked for and a compressed body is never inflated; a key the server
// echoes never reaches the reply; bounded_echo keeps whole code points.
#include <catch2/catch.hpp>

#include <chrono>

#include "planner/llm/chat_client.h"
#include "src/model/error.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/openai_test_server.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::llm;
using foonkb::test::OpenAiTestServer;
using foonkb::test::failure_of;
using foonkb::test::hello;

namespace {



}  // namespace

TEST_CASE("a reply larger than max_reply_bytes is refused as it arrives") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant(std::string(50'000'000, 'x')));
  ChatSettings settings = server.client_settings();
  settings.max_retries = 0;
  ChatClient client(settings);
  const auto started = std::chrono::steady_clock::now();
  const std::string failure = failure_of(client, hello());
  CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(10));
  CHECK(failure.find("the reply is larger than the limit of 4194304 bytes") != std::string::npos);

  server.enqueue(OpenAiTestServer::assistant(std::string(1000, 'y')));
  settings.max_reply_bytes = 500;
  ChatClient small(settings);
  CHECK(failure_of(small, hello()).find("larger than the limit of 500 bytes") != std::string::npos);
}

TEST_CASE("no compression is asked for, and a gzip body sent anyway is not inflated") {
  // 50 MB of zeros in about 50 kB: inflated, it would pass the reply cap many times over.
  const auto folder = test::scratch_folder("llm_hostile_gzip");
  REQUIRE(test::run_shell("head -c 50000000 /dev/zero | gzip -c > " + test::quoted((folder / "bomb.gz").string())).exit_code == 0);
  OpenAiTestServer server;
  server.enqueue({200, test::read_file(folder / "bomb.gz"), {{"Content-Encoding", "gzip"}}, {}});
  ChatSettings settings = server.client_settings();
  settings.max_retries = 0;
  ChatClient client(settings);
  const std::string failure = failure_of(client, hello());
  INFO(failure);
  CHECK(failure.find("not a chat completion") != std::string::npos);
  const auto requests = server.requests();
  REQUIRE(requests.size() == 1);
  CHECK(requests[0].headers.count("accept-encoding") == 0);
}

TEST_CASE("a key the server echoes in a reply is redacted before anything reads it") {
  OpenAiTestServer server;
  server.enqueue(OpenAiTestServer::assistant("your key is sk-hostile-1 and again sk-hostile-1"));
  ChatSettings settings = server.client_settings();
  settings.api_key = "sk-hostile-1";
  ChatClient client(settings);
  const ChatReply reply = client.complete(hello());
  CHECK(reply.content == "your key is [api key] and again [api key]");
  CHECK(reply.response.dump().find("sk-hostile-1") == std::string::npos);
}

TEST_CASE("bounded_echo keeps short replies and cuts long ones at a whole code point") {
  CHECK(bounded_echo("short", 10) == "short");
  const std::string cut = bounded_echo("ab玉ねぎ", 4);  // 玉 is three bytes: the cut falls inside it
  CHECK(cut.rfind("ab\n[... ", 0) == 0);
  CHECK(cut.find("9 more bytes of the reply cut]") != std::string::npos);
}
