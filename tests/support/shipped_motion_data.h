// What a motion test starts from: the shipped motion library, the two-arm robot
// (data/robot/dual_ur3e.json) and the sample kitchen's document (data/environments/dual_ur3e.json),
// to edit and load as the test's own kitchen.
#pragma once

#include <nlohmann/json.hpp>

#include "planner/motion/robot_model.h"
#include "planner/task/motion_library.h"
#include "src/model/input_file.h"
#include "tests/support/project_files.h"

namespace foonkb::test {

struct ShippedMotionData {
  task::MotionLibrary library = task::MotionLibrary::load(motion_library_file());
  motion::RobotModel robot = motion::load_robot_model(motion::default_robot_model_path());
  nlohmann::json document = read_json_file(environment_file());
};

}  // namespace foonkb::test
