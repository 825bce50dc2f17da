// The project's sample kitchen for the planner tests: the shipped motion library, the two UR3e arms'
// environment (data/environments/dual_ur3e.json), the world over both and its validator, and the
// sample recipes' targets (data/recipes/<name>/targets.json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/targets.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"

namespace foonkb::test {

// The six motions of the paper's robot (Pick, Place, Pour, Cut, Mix, Cook): the tests of the
// planner's search behaviour on the sample recipes are written for this library.
extern const std::vector<std::string> kPaperMotions;

// The shipped motion library with only the named motions.
task::MotionLibrary library_with(const std::vector<std::string>& motions);

struct SampleKitchen {
  SampleKitchen();
  // The shipped library with only the named motions.
  explicit SampleKitchen(const std::vector<std::string>& motions);
  // The world and the validator refer to the members before them.
  SampleKitchen(const SampleKitchen&) = delete;
  SampleKitchen& operator=(const SampleKitchen&) = delete;

  task::Targets recipe(const std::string& name) const;

  task::MotionLibrary library;
  task::Environment environment;
  task::World world;
  task::Validator validator;

 private:
  explicit SampleKitchen(task::MotionLibrary motions);
};

// The object called `name` in an environment document (for tests that edit a kitchen file); fails
// the test when there is none.
nlohmann::json& object_named(nlohmann::json& environment, const std::string& name);

}  // namespace foonkb::test
