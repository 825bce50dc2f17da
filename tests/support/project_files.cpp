#include "tests/support/project_files.h"

namespace foonkb::test {

std::filesystem::path source_file(const std::string& relative) { return std::filesystem::path(FOONKB_SOURCE_DIR) / relative; }

std::filesystem::path data_file(const std::string& relative) { return source_file("data") / relative; }

std::filesystem::path motion_library_file() { return data_file("motion_library.json"); }

std::filesystem::path environment_file() { return data_file("environments/dual_ur3e.json"); }

std::filesystem::path robot_file() { return data_file("robot/dual_ur3e.json"); }

std::filesystem::path targets_file(const std::string& recipe) { return data_file("recipes/" + recipe + "/targets.json"); }

std::filesystem::path project_recipe(const std::string& name) { return data_file("foon/" + name + ".txt"); }

}  // namespace foonkb::test
