// The robot's planning problem as PDDL through the binary (export --format pddl --env --targets):
// one action per motion and one that ends a scene, every predicate and name used is declared, the
// kitchen's things are the objects, and the initial facts and the scenes' wants are as many as the
// kitchen and the targets say.
#include <catch2/catch.hpp>
#include <filesystem>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/targets.h"
#include "src/model/identity.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/pddl_reader.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;

TEST_CASE("export --format pddl --env --targets writes the robot's domain and problem") {
  const auto recipe = GENERATE(as<std::string>{}, "gyudon", "tomato_salad", "scrambled_egg");
  INFO(recipe);
  const std::filesystem::path folder = scratch_folder("task_pddl/" + recipe);
  const CommandResult exported =
      run_foonkb(folder, "export --format pddl --env " + quoted(environment_file().string()) + " --targets " +
                             quoted(targets_file(recipe).string()) + " --out pddl");
  INFO(exported.output);
  REQUIRE(exported.exit_code == 0);
  const PddlTask task = PddlTask::read(read_file(folder / "pddl/domain.pddl"), read_file(folder / "pddl/problem.pddl"));
  CHECK(task.problems() == std::vector<std::string>{});

  const task::MotionLibrary library = task::MotionLibrary::load(motion_library_file());
  const task::Environment kitchen = task::Environment::load(environment_file(), library);
  const task::Targets targets = task::Targets::load(targets_file(recipe), library);
  CHECK(task.actions.size() == library.motions().size() + 1);
  for (size_t m = 0; m < library.motions().size(); ++m) {
    INFO(library.motions()[m].name);
    const SExpression* parameters = task.actions[m]->after(":parameters");
    REQUIRE(parameters);
    size_t variables = 0;
    for (const SExpression& item : parameters->items) variables += !item.is_list && item.atom.starts_with("?");
    CHECK(variables == library.motions()[m].variables.size());
  }

  size_t scenes = 0, wants = 0;
  for (const task::TargetScene& scene : targets.scenes) {
    if (!scene.relevant || scene.targets.empty()) continue;
    ++scenes;
    for (const task::TargetState& target : scene.targets)
      wants += target.attributes.size() + (target.contents ? 1 + target.contents->size() : 0);
  }
  const size_t things = kitchen.hands.size() + kitchen.regions.size() + kitchen.objects.size();
  CHECK(task.names.size() == things + 1 + scenes);  // the scenes and "start"

  size_t solids = 0, uses = 0, reaches = 0;
  for (const task::EnvironmentObject& object : kitchen.objects) {
    solids += object.form == task::PhysicalForm::Solid;
    uses += !object.use.empty();
  }
  for (const task::Hand& hand : kitchen.hands) reaches += hand.reaches ? hand.reaches->size() : kitchen.regions.size();
  const size_t places_and_values = kitchen.objects.size() * (1 + library.attributes().size());
  CHECK(task.init.size() == places_and_values + solids + uses + reaches + 1 + scenes + wants);

  REQUIRE(task.goal);
  CHECK(text_of(*task.goal).starts_with("(current-scene "));
  CHECK(text_of(*task.goal) != "(current-scene start)");
}

TEST_CASE("export --format pddl --env without --targets is a usage error, a bad kitchen bad input") {
  const std::filesystem::path folder = scratch_folder("task_pddl/errors");
  const CommandResult no_targets = run_foonkb(folder, "export --format pddl --env " + quoted(environment_file().string()));
  CHECK(no_targets.exit_code == 1);
  CHECK_THAT(no_targets.output, Catch::Contains("--targets"));
  const std::filesystem::path kitchen = write_scratch_file("task_pddl/errors/kitchen.json", "{\"name\": 3}");
  const CommandResult bad = run_foonkb(folder, "export --format pddl --env " + quoted(kitchen.string()) + " --targets " +
                                                   quoted(targets_file("gyudon").string()) + " --out pddl");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.output, Catch::Contains("kitchen.json"));
  CHECK(!std::filesystem::exists(folder / "pddl"));
}
