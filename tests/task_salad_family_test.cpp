// The offline planner on a recipe that grows: the k-vegetable salad (bench/salad_family.h), where
// a plan made one scene at a time puts the knife down and picks it up again in every scene.
#include <catch2/catch.hpp>

#include <string>

#include "bench/salad_family.h"
#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/offline_planner.h"
#include "planner/task/targets.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/model/input_file.h"
#include "tests/support/project_files.h"

using namespace foonkb;
using namespace foonkb::task;

namespace {

// One salad of the family in the dual UR3e kitchen, and its default plan.
struct Salad {
  explicit Salad(size_t k, PlannerSettings settings = {}, bench::SaladKitchen which = bench::SaladKitchen::Utensils)
      : name("salad_" + std::to_string(k)),
        library(MotionLibrary::load(test::motion_library_file())),
        environment(Environment::parse(
            bench::salad_environment(read_json_file(test::environment_file(), "kitchen file"), k, which), name,
            library)),
        world(library, environment),
        targets(Targets::parse(bench::salad_targets(k), name, library)),
        planner(world, targets, settings),
        result(planner.plan()) {}

  std::string name;
  MotionLibrary library;
  Environment environment;
  World world;
  Targets targets;
  OfflinePlanner planner;
  PlanResult result;
};

size_t count_steps(const Plan& plan, const std::string& motion, const std::string& object) {
  size_t count = 0;
  for (const PlanStep& step : plan.steps)
    if (const std::string* argument = step.argument("object"); step.motion == motion && argument && *argument == object)
      ++count;
  return count;
}

}  // namespace

TEST_CASE("a growing salad: the default plan stays within 15 % of the planner's lower bound") {
  struct Size {
    size_t k;
    bench::SaladKitchen which;
    size_t objects;
  };
  for (const Size size : {Size{8, bench::SaladKitchen::Utensils, 12}, Size{12, bench::SaladKitchen::Whole, 28}}) {
    INFO("k = " << size.k << ", " << size.objects << " objects");
    const Salad salad(size.k, {}, size.which);
    REQUIRE(salad.environment.objects.size() == size.objects);
    REQUIRE(salad.targets.scenes.size() == size.k + 1);
    const PlanResult& result = salad.result;
    REQUIRE(result.solved());
    const ValidationResult check = Validator(salad.world).validate(result.plan);
    REQUIRE(check.ok());
    CHECK(salad.planner.satisfied(check.final_state, salad.targets.scenes.size() - 1));
    REQUIRE(result.fewest_possible > 0);
    CHECK(result.fewest_possible <= result.plan.steps.size());
    // Scene by scene, the knife goes back after each cut: 46 steps where no plan has fewer than 30 at k = 8.
    CHECK(static_cast<double>(result.plan.steps.size()) <= 1.15 * static_cast<double>(result.fewest_possible));
    CHECK(count_steps(result.plan, "Pick", "knife") == 1);
  }
}

TEST_CASE("a growing salad: the shorter plan comes from the weighted searches after the proof") {
  PlannerSettings no_improvement;
  no_improvement.improve_expansions = 0;
  const Salad unimproved(8, no_improvement);
  const Salad improved(8);
  REQUIRE(unimproved.result.solved());
  REQUIRE(improved.result.solved());
  // Both proofs stop at the same lower bound; only the improved plan comes near it.
  CHECK(unimproved.result.fewest_possible == improved.result.fewest_possible);
  CHECK(static_cast<double>(unimproved.result.plan.steps.size()) >
        1.15 * static_cast<double>(unimproved.result.fewest_possible));
  CHECK(improved.result.plan.steps.size() < unimproved.result.plan.steps.size());
  CHECK_FALSE((improved.result.status == PlanStatus::ProvenShortest));
}

TEST_CASE("a growing salad: a weighted search that runs out of states below the plan's length proves it shortest") {
  // At k = 5 the proof's 1,000 states leave 22 steps unproven; the weighted searches exhaust every
  // state under 22 steps within 2,000.
  PlannerSettings settings;
  settings.improve_expansions = 2'000;
  const Salad salad(5, settings);
  REQUIRE(salad.result.solved());
  CHECK((salad.result.status == PlanStatus::ProvenShortest));
  CHECK(salad.result.plan.steps.size() == 22);
  CHECK(salad.result.fewest_possible == 22);
  PlannerSettings fewer = settings;
  fewer.improve_expansions = 0;
  const Salad unproven(5, fewer);
  CHECK_FALSE((unproven.result.status == PlanStatus::ProvenShortest));
  CHECK(unproven.result.plan.steps.size() == 22);
}
