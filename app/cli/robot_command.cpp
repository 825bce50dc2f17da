// foonkb robot: the robot model the motion planner uses, as URDF for RViz, MoveIt and check_urdf
// (data/robot/dual_ur3e.urdf is this command's output for the shipped model).
#include <iostream>

#include "app/cli/command.h"
#include "app/pipeline/work_files.h"
#include "planner/motion/robot_model.h"
#include "planner/motion/robot_urdf.h"
#include "src/model/error.h"

namespace foonkb::cli {

namespace {

struct RobotOptions {
  std::string robot, urdf;
};

void run(const RobotOptions& options) {
  const std::string urdf = motion::robot_urdf(motion::load_robot_model(options.robot));
  if (options.urdf == "-") {
    std::cout << urdf << std::flush;
    if (!std::cout) throw Error(ErrorKind::Failed, "writing to the standard output failed");
    return;
  }
  pipeline::write_text_file(options.urdf, urdf);
  std::cout << "wrote " << options.urdf << "\n";
}

}  // namespace

void add_robot_command(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<RobotOptions>();
  options->robot = motion::default_robot_model_path().string();
  CLI::App* command = app.add_subcommand("robot", helper_summary("robot"));
  command->add_option("--robot", options->robot, "robot model JSON")->capture_default_str();
  command->add_option("--urdf", options->urdf, "URDF file to write ('-': standard output)")->required();
  command->callback([options] { run(*options); });
}

}  // namespace foonkb::cli
