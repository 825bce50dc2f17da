// UniversePreparations: the status the universe's recipes have an ingredient in when they put it
// into a container of a kind. A video that shows the onion going into the pan and never shows it
// cut still means a cut onion, because nearly every unit of the universe that puts an onion into a
// frying pan takes a chopped one. Read from the units whose output places an object in a container its input
// was not in, with the input's states grounded by the grounding map ("chopped" -> status cut).
// with_preparations() completes a recipe's targets with it before planning, so that the planner's
// search finds the steps the video leaves out; targets that name a status keep theirs.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "planner/task/environment.h"
#include "planner/task/grounding.h"
#include "planner/task/targets.h"
#include "src/model/universe.h"

namespace foonkb::perception {

class UniversePreparations {
 public:
  UniversePreparations(const Universe& universe, const task::GroundingMap& grounding);

  // The status more than half of the units that put `label` into `container` give it, counting
  // only units whose input has a status; "" when no unit does, or no status has a majority.
  std::string status_going_in(std::string_view label, std::string_view container) const;

 private:
  using Key = std::pair<std::string, std::string>;  // canonical labels of the object and its container
  const task::GroundingMap& grounding_;
  std::map<Key, std::map<std::string, int>> statuses_;  // -> status -> units
  std::map<Key, int> units_;
};

// `targets` where each ingredient a scene places in a container, with no status of its own in that
// scene and none given earlier, also has the status the universe puts it in with, when that status
// differs from the kitchen's and the library declares it.
task::Targets with_preparations(const task::Targets& targets, const UniversePreparations& preparations,
                                const task::Environment& environment, const task::MotionLibrary& library);

}  // namespace foonkb::perception
