// The LLM's plan reply (plan --planner llm): any text is plan steps or the reason it cannot be used,
// never an error; a reason is the feedback of the next round, so it is valid UTF-8.
#include <variant>

#include "planner/llm/plan_reply.h"
#include "src/model/text.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/shipped_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  const auto reply = llm::parse_plan_reply(std::string(fuzz::text_of(data, size)), fuzz::shipped_library());
  if (const auto* problem = std::get_if<std::string>(&reply); problem && invalid_utf8_offset(*problem) != std::string::npos)
    __builtin_trap();
  return 0;
}
