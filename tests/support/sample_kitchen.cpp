#include "tests/support/sample_kitchen.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>

#include "tests/support/files.h"

#include "tests/support/project_files.h"

namespace foonkb::test {

task::MotionLibrary library_with(const std::vector<std::string>& motions) {
  nlohmann::json document = read_json(motion_library_file());
  nlohmann::json kept = nlohmann::json::array();
  for (const nlohmann::json& motion : document["motions"])
    if (std::find(motions.begin(), motions.end(), motion["name"].get<std::string>()) != motions.end()) kept.push_back(motion);
  REQUIRE(kept.size() == motions.size());
  document["motions"] = kept;
  return task::MotionLibrary::parse(document, motion_library_file().string());
}

const std::vector<std::string> kPaperMotions = {"Pick", "Place", "Pour", "Cut", "Mix", "Cook"};

SampleKitchen::SampleKitchen() : SampleKitchen(task::MotionLibrary::load(motion_library_file())) {}

SampleKitchen::SampleKitchen(const std::vector<std::string>& motions) : SampleKitchen(library_with(motions)) {}

SampleKitchen::SampleKitchen(task::MotionLibrary motions)
    : library(std::move(motions)),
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
