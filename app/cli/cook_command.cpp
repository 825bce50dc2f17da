// foonkb cook: a dish of the universe cooked in a robot kitchen: the task tree retrieved with the
// kitchen, grounded, the robot's part planned, validated and motion-planned (a step without a motion
// fed back to the task planner), the rest human steps; the script written (JSON and text) and merged
// into the knowledge base.
#include <algorithm>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/command_line.h"
#include "app/cli/terminal_progress.h"
#include "app/pipeline/cook.h"

namespace foonkb::cli {
namespace {

struct CookOptions {
  pipeline::CookRequest request;
  bool no_merge = false, no_motion = false;
};

void run(const CookOptions& options, const GlobalOptions& global) {
  pipeline::CookRequest request = options.request;
  request.merge = !options.no_merge;
  request.motion = !options.no_motion;
  TerminalProgress progress;
  const pipeline::CookReport report = pipeline::cook(request, global.database_path(), progress);
  std::cout << report.recipe << ": " << report.steps.size() << " units, " << report.robot_units << " by the robot ("
            << report.actions << " actions), " << report.human_units << " by a human\n";
  for (size_t i = 0; i < report.steps.size(); ++i) {
    const pipeline::CookStep& step = report.steps[i];
    std::cout << "  " << i + 1 << ". " << step.motion << ": ";
    if (step.by_robot) {
      std::cout << "robot, " << step.actions.size() << " actions";
      if (report.motion_planned)
        std::cout << ", " << std::count_if(step.motions.begin(), step.motions.end(), [](const auto& motion) { return motion.solved; })
                  << " with a motion";
      std::cout << "\n";
    } else {
      std::cout << "human (" << step.reason << ")\n";
    }
  }
  if (report.motion_planned) std::cout << pipeline::motion_summary(report) << "\n";
  for (const std::string& note : report.notes) std::cout << "note: " << note << "\n";
  std::cout << "wrote: " << report.files.json.string() << ", " << report.files.text.string() << "\n";
  if (report.merged) std::cout << merged_line(*report.merged) << "\n";
}

}  // namespace

void add_cook_command(CLI::App& app, const GlobalOptions& global) {
  auto options = std::make_shared<CookOptions>();
  pipeline::CookRequest& request = options->request;
  CLI::App* command = app.add_subcommand("cook", helper_summary("cook"));
  command->add_option("--goal", request.dish.goal, "Object label of the dish, e.g. sandwich")->required();
  command->add_option("--state", request.dish.states, "A state the dish must have, e.g. \"on[plate]\" (repeatable)");
  command->add_option("--env", request.environment, "environment JSON (the robot's kitchen)")->required();
  command->add_option("--out", request.out, "script JSON to write; the text form goes beside it (.txt)")->required();
  command->add_option("--strategy", request.dish.strategy, "greedy or optimal tree retrieval")
      ->check(CLI::IsMember({"greedy", "optimal"}))
      ->capture_default_str();
  command->add_option("--costs", request.dish.costs, "JSON file of per-motion unit costs (default: 1 per unit)");
  command->add_option("--level", request.dish.level, "Reference level the goal is matched at: 2 or 3")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  command->add_option("--planner", request.planner, "offline (default) or llm");
  command->add_option("--max-expansions", request.planner_settings.offline.max_expansions, "offline search limit in states, per batch of robot units")
      ->capture_default_str();
  command->add_option("--library", request.library, "motion library JSON (default data/motion_library.json)");
  command->add_option("--grounding", request.grounding, "grounding map JSON (default data/grounding.json)");
  command->add_option("--robot", request.robot, "robot model JSON for motion planning (default data/robot/dual_ur3e.json)");
  command->add_option("--motion-rounds", request.motion_rounds, "task-level re-plans of a segment after a step without a motion")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("--no-motion", options->no_motion, "plan no motion: the robot's part is planned and validated only");
  command->add_flag("--no-merge", options->no_merge, "do not merge the script into the knowledge base");
  command->callback([options, &global] {
    options->request.planner_settings.chat.fill_from_environment();
    run(*options, global);
  });
}

}  // namespace foonkb::cli
