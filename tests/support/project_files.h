// Files of the source tree that tests read in place: the project's data/ (motion library, the
// dual-UR3e kitchen, the recipes' targets, FOON recipes) and the fixtures beside this header.
#pragma once

#include <filesystem>
#include <string>

namespace foonkb::test {

// <source tree>/<relative>, e.g. "tests/support/gyudon_plan.txt".
std::filesystem::path source_file(const std::string& relative);

// <source tree>/data/<relative>, e.g. "robot/dual_ur3e.json".
std::filesystem::path data_file(const std::string& relative);

// data/motion_library.json.
std::filesystem::path motion_library_file();

// data/environments/dual_ur3e.json: the kitchen of the two UR3e arms.
std::filesystem::path environment_file();

// data/robot/dual_ur3e.json: the two UR3e arms' kinematics and limits.
std::filesystem::path robot_file();

// data/recipes/<recipe>/targets.json.
std::filesystem::path targets_file(const std::string& recipe);

// data/foon/<name>.txt.
std::filesystem::path project_recipe(const std::string& name);

}  // namespace foonkb::test
