// Target-state accuracy: how many of the target states a person wrote for a video's scenes an
// estimate has. A target state is one object's one attribute value at the end of one scene
// ("scene 5: onion place frying pan"), or a container's contents as one set. The expected targets
// are in the truth files' form: [{"scene": n (1-based), "targets": [{"object", "place", "status",
// "contents"}]}]. States the estimate has beyond them count as extra, not as misses.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/task/targets.h"

namespace foonkb::perception {

struct TargetAccuracy {
  size_t expected = 0;  // target states written by hand
  size_t found = 0;     // of them, in the estimate
  size_t extra = 0;     // estimated states of scenes with targets that are not expected
  std::vector<std::string> missed;  // "scene 5: onion status cut"
  double recall() const { return expected ? static_cast<double>(found) / static_cast<double>(expected) : 1.0; }
};

TargetAccuracy target_accuracy(const nlohmann::json& expected_targets, const task::Targets& estimated);

}  // namespace foonkb::perception
