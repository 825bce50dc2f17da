#include "tests/support/sample_kitchen.h"

#include "tests/support/project_files.h"

namespace foonkb::test {

SampleKitchen::SampleKitchen()
    : library(task::MotionLibrary::load(motion_library_file())),
      environment(task::Environment::load(environment_file(), library)),
      world(library, environment),
      validator(world) {}

task::Targets SampleKitchen::recipe(const std::string& name) const { return task::Targets::load(targets_file(name), library); }

}  // namespace foonkb::test
