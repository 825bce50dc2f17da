// The vision LLM's targets reply (ingest --targets-from llm): any text is a scene's relevance and
// targets in the kitchen's names, or a refusal (which sends the reason back and, after the last
// round, falls back to the lexicon).
#include "planner/llm/chat_client.h"
#include "planner/perception/llm_targets.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/shipped_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foonkb;
  // The estimator keeps a client for estimate(); parse_reply sends nothing.
  static llm::ChatClient client(llm::ChatSettings{.base_url = "http://127.0.0.1:9/v1", .model = "fuzz"});
  static const perception::LlmTargetEstimator estimator(client, fuzz::shipped_library(), fuzz::shipped_kitchen(),
                                                        fuzz::shipped_lexicon());
  fuzz::refusal_allowed([&] {
    bool relevant = true;
    const auto targets = estimator.parse_reply(std::string(fuzz::text_of(data, size)), relevant);
    for (const task::TargetState& target : targets)
      if (!fuzz::shipped_kitchen().find_object(target.object) && !fuzz::shipped_kitchen().find_hand(target.object))
        __builtin_trap();
  });
  return 0;
}
