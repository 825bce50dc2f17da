#include "tests/support/sample_kitchen.h"

#include <catch2/catch.hpp>

#include <algorithm>

#include "tests/support/project_files.h"

namespace foonkb::test {

SampleKitchen::SampleKitchen()
    : library(task::MotionLibrary::load(motion_library_file())),
      environment(task::Environment::load(environment_file(), library)),
      world(library, environment),
      validator(world) {}

task::Targets SampleKitchen::recipe(const std::string& name) const { return task::Targets::load(targets_file(name), library); }

nlohmann::json& object_named(nlohmann::json& environment, const std::string& name) {
  nlohmann::json& objects = environment["objects"];
  auto found = std::find_if(objects.begin(), objects.end(), [&](const nlohmann::json& object) { return object["name"] == name; });
  INFO("object " << name);
  REQUIRE(found != objects.end());
  return *found;
}

}  // namespace foonkb::test
