// The robot's planning problem as PDDL through the binary (export --format pddl --env --targets):
// one action per motion and one that ends a scene, every predicate and name used is declared, the
// kitchen's things are the objects, the initial facts and the scenes' wants are as many as the
// kitchen and the targets say, and the plan the validator accepts solves the problem.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "planner/task/targets.h"
#include "src/model/identity.h"
#include "src/model/pddl_names.h"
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

namespace {

using Bindings = std::map<std::string, std::string>;

// A PDDL state machine over the exported task, ADL as the domain uses it (and, or, not, imply,
// exists, forall, =, when, derived predicates by fixpoint): an independent reading of what the
// domain says, to run a plan the validator accepts through it.
class Simulation {
 public:
  explicit Simulation(const PddlTask& task) : task_(task) {
    if (const SExpression* types = task.domain.find(":types"))
      for (const auto& [type, parent] : typed(*types, 1)) parents_[type] = parent->atom;
    for (const auto& [name, type] : task.names) objects_.emplace_back(name, type);
    for (const SExpression* fact : task.init) facts_.insert(text_of(*fact));
  }

  // Applies the action when its parameters' types and its preconditions hold; false when not.
  bool apply(const std::string& name, const std::vector<std::string>& arguments) {
    const SExpression* action = nullptr;
    for (const SExpression* each : task_.actions)
      if (text_of(each->items.at(1)) == name) action = each;
    if (!action) return false;
    const auto parameters = typed(*action->after(":parameters"), 0);
    if (parameters.size() != arguments.size()) return false;
    Bindings bindings;
    for (size_t i = 0; i < parameters.size(); ++i) {
      auto object = task_.names.find(arguments[i]);
      if (object == task_.names.end() || !is_a(object->second, *parameters[i].second)) return false;
      bindings[parameters[i].first] = arguments[i];
    }
    const std::set<std::string> now = with_derived(facts_);
    if (!holds(*action->after(":precondition"), now, bindings)) return false;
    std::set<std::string> added, deleted;
    effects(*action->after(":effect"), now, bindings, added, deleted);
    for (const std::string& fact : deleted) facts_.erase(fact);
    facts_.insert(added.begin(), added.end());
    return true;
  }
  bool holds(const SExpression& formula) const {
    Bindings none;
    return holds(formula, with_derived(facts_), none);
  }

 private:
  // A typed list from `from` on: (name, type expression) pairs; untyped names are objects.
  std::vector<std::pair<std::string, const SExpression*>> typed(const SExpression& list, size_t from) const {
    static const SExpression object_type{"object", {}, false};
    std::vector<std::pair<std::string, const SExpression*>> result;
    size_t pending = 0;
    for (size_t i = from; i < list.items.size(); ++i) {
      if (!list.items[i].is_list && list.items[i].atom == "-" && i + 1 < list.items.size()) {
        for (size_t p = result.size() - pending; p < result.size(); ++p) result[p].second = &list.items[i + 1];
        pending = 0;
        ++i;
      } else {
        result.emplace_back(list.items[i].atom, &object_type);
        ++pending;
      }
    }
    return result;
  }

  bool is_a(std::string type, const SExpression& wanted) const {
    if (wanted.is_list) {
      for (size_t i = 1; i < wanted.items.size(); ++i)
        if (is_a(type, wanted.items[i])) return true;
      return false;
    }
    for (int depth = 0; depth < 16; ++depth) {
      if (type == wanted.atom || wanted.atom == "object") return true;
      auto parent = parents_.find(type);
      if (parent == parents_.end()) return false;
      type = parent->second;
    }
    return false;
  }
  std::vector<std::string> of_type(const SExpression& type) const {
    std::vector<std::string> names;
    for (const auto& [name, object_type] : objects_)
      if (is_a(object_type, type)) names.push_back(name);
    return names;
  }

  std::string ground(const SExpression& atom, const Bindings& bindings) const {
    std::string text = "(";
    for (size_t i = 0; i < atom.items.size(); ++i) {
      const std::string& word = atom.items[i].atom;
      auto bound = bindings.find(word);
      text += (i ? " " : "") + (bound != bindings.end() ? bound->second : word);
    }
    return text + ")";
  }

  // Calls `each` for the bindings of the typed variables of `list` over the objects, all of them while
  // it returns want_all; returns whether all (want_all) or some (else) bindings gave true.
  template <typename Each>
  bool for_bindings(const SExpression& list, Bindings& bindings, const Each& each, bool want_all) const {
    const auto variables = typed(list, 0);
    std::function<bool(size_t)> next = [&](size_t v) -> bool {
      if (v == variables.size()) return each();
      const std::string& variable = variables[v].first;
      const std::optional<std::string> outer =
          bindings.count(variable) ? std::optional<std::string>(bindings[variable]) : std::nullopt;
      bool result = want_all;
      for (const std::string& name : of_type(*variables[v].second)) {
        bindings[variable] = name;
        if (next(v + 1) != want_all) {
          result = !want_all;
          break;
        }
      }
      if (outer) bindings[variable] = *outer;
      else bindings.erase(variable);
      return result;
    };
    return next(0);
  }

  bool holds(const SExpression& formula, const std::set<std::string>& facts, Bindings& bindings) const {
    const std::string head = formula.head();
    if (head == "and") {
      for (size_t i = 1; i < formula.items.size(); ++i)
        if (!holds(formula.items[i], facts, bindings)) return false;
      return true;
    }
    if (head == "or") {
      for (size_t i = 1; i < formula.items.size(); ++i)
        if (holds(formula.items[i], facts, bindings)) return true;
      return false;
    }
    if (head == "not") return !holds(formula.items[1], facts, bindings);
    if (head == "imply") return !holds(formula.items[1], facts, bindings) || holds(formula.items[2], facts, bindings);
    if (head == "exists" || head == "forall") {
      const bool all = head == "forall";
      return for_bindings(formula.items[1], bindings, [&] { return holds(formula.items[2], facts, bindings); }, all);
    }
    if (head == "=") {
      auto value = [&](const SExpression& item) {
        auto bound = bindings.find(item.atom);
        return bound != bindings.end() ? bound->second : item.atom;
      };
      return value(formula.items[1]) == value(formula.items[2]);
    }
    return facts.count(ground(formula, bindings)) > 0;
  }

  void effects(const SExpression& effect, const std::set<std::string>& facts, Bindings& bindings,
               std::set<std::string>& added, std::set<std::string>& deleted) const {
    const std::string head = effect.head();
    if (head == "and") {
      for (size_t i = 1; i < effect.items.size(); ++i) effects(effect.items[i], facts, bindings, added, deleted);
    } else if (head == "forall") {
      for_bindings(effect.items[1], bindings, [&] {
        effects(effect.items[2], facts, bindings, added, deleted);
        return true;
      }, true);
    } else if (head == "when") {
      if (holds(effect.items[1], facts, bindings)) effects(effect.items[2], facts, bindings, added, deleted);
    } else if (head == "not") {
      deleted.insert(ground(effect.items[1], bindings));
    } else {
      added.insert(ground(effect, bindings));
    }
  }

  // The facts with every derived predicate's, to a fixpoint.
  std::set<std::string> with_derived(std::set<std::string> facts) const {
    for (bool changed = true; changed;) {
      changed = false;
      for (const SExpression* rule : task_.domain.find_all(":derived")) {
        const SExpression& predicate = rule->items.at(1);
        Bindings bindings;
        SExpression parameters = predicate;
        parameters.items.erase(parameters.items.begin());
        SExpression atom{"", {predicate.items.front()}, true};
        for (const auto& [variable, type] : typed(parameters, 0)) atom.items.push_back(SExpression{variable, {}, false});
        for_bindings(parameters, bindings, [&] {
          if (holds(rule->items.at(2), facts, bindings) && facts.insert(ground(atom, bindings)).second) changed = true;
          return true;
        }, true);
      }
    }
    return facts;
  }

  const PddlTask& task_;
  std::map<std::string, std::string> parents_;
  std::vector<std::pair<std::string, std::string>> objects_;
  std::set<std::string> facts_;
};

}  // namespace

TEST_CASE("the validated gyudon plan, with a reach-scene after each scene's last step, solves the PDDL problem") {
  const std::filesystem::path folder = scratch_folder("task_pddl/plan");
  const CommandResult exported =
      run_foonkb(folder, "export --format pddl --env " + quoted(environment_file().string()) + " --targets " +
                             quoted(targets_file("gyudon").string()) + " --out pddl");
  REQUIRE(exported.exit_code == 0);
  const PddlTask task = PddlTask::read(read_file(folder / "pddl/domain.pddl"), read_file(folder / "pddl/problem.pddl"));
  Simulation simulation(task);
  std::vector<std::string> scenes;
  for (const auto& [name, type] : task.names)
    if (type == "scene") scenes.push_back(name);
  size_t reached = 0;
  std::string scene = "start";
  auto reach_scenes = [&] {
    for (bool moved = true; moved;) {
      moved = false;
      for (const SExpression* fact : task.init)
        if (fact->head() == "next-scene" && fact->items[1].atom == scene && simulation.apply("reach-scene", {scene, fact->items[2].atom})) {
          scene = fact->items[2].atom;
          ++reached;
          moved = true;
        }
    }
  };
  std::istringstream plan(read_file(source_file("tests/support/gyudon_plan.txt")));
  for (std::string line; std::getline(plan, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    for (size_t start = 0; start <= line.size();) {
      const size_t bar = std::min(line.find('|', start), line.size());
      fields.push_back(pddl_symbol(line.substr(start, bar - start)));
      start = bar + 1;
    }
    INFO(line);
    const std::string motion = fields.front();
    fields.erase(fields.begin());
    REQUIRE(simulation.apply(motion, fields));
    reach_scenes();
  }
  CHECK(reached == scenes.size() - 1);  // every scene but "start"
  REQUIRE(task.goal);
  CHECK(simulation.holds(*task.goal));
  // A step the kitchen does not allow is refused: picking the seasoning, which is no solid.
  Simulation fresh(task);
  CHECK_FALSE(fresh.apply("pick", {"seasoning", "left_hand", "sauce_cup"}));
  CHECK(fresh.apply("pick", {"onion", "left_hand", "left_storage"}));
  CHECK_FALSE(fresh.apply("pick", {"knife", "left_hand", "right_storage"}));  // the hand holds the onion
}
