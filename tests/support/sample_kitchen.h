// The project's sample kitchen for the planner tests: the shipped motion library, the two UR3e arms'
// environment (data/environments/dual_ur3e.json), the world over both and its validator, and the
// sample recipes' targets (data/recipes/<name>/targets.json).
#pragma once

#include <string>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/targets.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"

namespace foonkb::test {

struct SampleKitchen {
  SampleKitchen();
  // The world and the validator refer to the members before them.
  SampleKitchen(const SampleKitchen&) = delete;
  SampleKitchen& operator=(const SampleKitchen&) = delete;

  task::Targets recipe(const std::string& name) const;

  task::MotionLibrary library;
  task::Environment environment;
  task::World world;
  task::Validator validator;
};

}  // namespace foonkb::test
