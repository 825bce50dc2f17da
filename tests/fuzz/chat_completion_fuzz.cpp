// An OpenAI-compatible server's response body: any bytes are a chat completion's reply or none
// (the client then refuses the body, naming the endpoint), never an exception.
#include "planner/llm/chat_completion.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foonkb::llm::parse_chat_completion(std::string(foonkb::fuzz::text_of(data, size)));
  return 0;
}
