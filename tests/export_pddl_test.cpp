// PDDL of FOON recipes through the binary: the domain has one action per unit, every predicate and
// name it uses is declared, and the recipe's own order of units is a plan of the problem.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "importers/recipe_reader.h"
#include "src/model/identity.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"
#include "tests/support/pddl_reader.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;
using namespace foonkb::test;

namespace {

// Applies each action in domain order (the units' order) to the initial facts, STRIPS-style: its
// preconditions must hold, then its deletions go and its additions come. Returns the facts at the
// end, or fails the test at the first action that does not apply.
std::set<std::string> run_in_order(const PddlTask& task) {
  std::set<std::string> facts;
  for (const SExpression* fact : task.init) facts.insert(text_of(*fact));
  for (const SExpression* action : task.actions) {
    INFO("action " << text_of(action->items.at(1)));
    for (const SExpression* condition : PddlTask::conjuncts(*action->after(":precondition"))) {
      INFO("precondition " << text_of(*condition));
      CHECK(facts.count(text_of(*condition)) == 1);
    }
    std::vector<std::string> added;
    for (const SExpression* effect : PddlTask::conjuncts(*action->after(":effect"))) {
      if (effect->head() == "not") facts.erase(text_of(effect->items.at(1)));
      else added.push_back(text_of(*effect));
    }
    facts.insert(added.begin(), added.end());
  }
  return facts;
}

}  // namespace

TEST_CASE("export --format pddl writes a recipe's units as actions its own order solves") {
  const auto recipe_name = GENERATE(as<std::string>{}, "peanut_butter_sandwich", "scrambled_eggs", "gyudon");
  INFO(recipe_name);
  const std::filesystem::path folder = scratch_folder("export_pddl/" + recipe_name);
  const std::string database = (folder / "kb.db").string();
  REQUIRE(run_foonkb(folder, "import " + quoted(project_recipe(recipe_name).string()), database).exit_code == 0);
  const CommandResult exported = run_foonkb(folder, "export --format pddl --kind foon-text --recipe " + recipe_name + " --out pddl", database);
  INFO(exported.output);
  REQUIRE(exported.exit_code == 0);

  const Recipe recipe = read_recipe_file(project_recipe(recipe_name)).recipe;
  const PddlTask task = PddlTask::read(read_file(folder / "pddl/domain.pddl"), read_file(folder / "pddl/problem.pddl"));
  CHECK(task.problems() == std::vector<std::string>{});
  CHECK(task.actions.size() == recipe.units.size());
  CHECK(task.names.size() == object_labels(recipe).size());
  for (const auto& [name, type] : task.names) CHECK(type == "object");
  CHECK(!task.init.empty());
  REQUIRE(task.goal);
  const std::vector<const SExpression*> goal = PddlTask::conjuncts(*task.goal);
  CHECK(!goal.empty());

  const std::set<std::string> reached = run_in_order(task);
  for (const SExpression* fact : goal) {
    INFO("goal " << text_of(*fact));
    CHECK(reached.count(text_of(*fact)) == 1);
  }
}

TEST_CASE("export --format pddl to the standard output writes the domain, then the problem") {
  const std::filesystem::path folder = scratch_folder("export_pddl/stdout");
  const std::string database = (folder / "kb.db").string();
  REQUIRE(run_foonkb(folder, "import " + quoted(project_recipe("peanut_butter_sandwich").string()), database).exit_code == 0);
  const CommandResult exported = run_foonkb(folder, "export --format pddl --recipe peanut_butter_sandwich 2>/dev/null", database);
  REQUIRE(exported.exit_code == 0);
  const std::vector<SExpression> both = read_s_expressions(exported.output);
  REQUIRE(both.size() == 2);
  CHECK(both[0].find("domain"));
  CHECK(both[1].find("problem"));
  CHECK(both[1].find(":domain"));
}

TEST_CASE("export --format pddl without a recipe, tree or kitchen is a usage error") {
  const std::filesystem::path folder = scratch_folder("export_pddl/no_goal");
  const std::string database = (folder / "kb.db").string();
  REQUIRE(run_foonkb(folder, "import " + quoted(project_recipe("peanut_butter_sandwich").string()), database).exit_code == 0);
  const CommandResult exported = run_foonkb(folder, "export --format pddl", database);
  CHECK(exported.exit_code == 1);
  CHECK_THAT(exported.output, Catch::Contains("--recipe") && Catch::Contains("--targets"));
  CHECK(run_foonkb(folder, "export --format dot --env x.json --targets y.json", database).exit_code == 1);
}
