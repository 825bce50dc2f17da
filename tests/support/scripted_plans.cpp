#include "tests/support/scripted_plans.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace foonkb::test {

ScriptedPlan beef_stir_fry_plan() {
  return {
      {"Pick", {"frying pan", "Right hand", "Right storage"}},
      {"Place", {"frying pan", "Right hand", "stove"}},
      {"Pick", {"meat tray", "Left hand", "Left storage"}},
      {"Pour", {"meat tray", "Left hand", "frying pan"}},
      {"Pick", {"spatula", "Right hand", "Right storage"}},
      {"Cook", {"frying pan", "Right hand", "spatula", "stove"}},
      {"Place", {"meat tray", "Left hand", "Left storage"}},
      {"Place", {"spatula", "Right hand", "Right storage"}},
      {"Pick", {"frying pan", "Right hand", "stove"}},
      {"Pour", {"frying pan", "Right hand", "plate"}},
  };
}

std::string plan_reply(const ScriptedPlan& plan, size_t from, size_t to) {
  nlohmann::json reply = {{"thoughts", "One step at a time, each hand where it can reach."}, {"steps", nlohmann::json::array()}};
  for (size_t i = from; i < std::min(to, plan.size()); ++i)
    reply["steps"].push_back({{"scene", 1}, {"motion", plan[i].motion}, {"arguments", plan[i].arguments}});
  return reply.dump();
}

}  // namespace foonkb::test
